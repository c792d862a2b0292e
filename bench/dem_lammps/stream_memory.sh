#!/usr/bin/env bash
# What collision_stream saves: a bed of N glass beads (1 mm, Hertz-Mindlin, 10 MPa) poured into
# a box and settling under gravity, run by `maic run` on dem_lammps.device (one process) with
# the collision log held in the collisions table and then streamed to <node>.collisions.h5, one
# after the other: the collisions logged, the wall time and the peak resident memory of each
# (GNU time's %M), and the streamed file's size (docs/scaling.md).
# Usage: bench/dem_lammps/stream_memory.sh [N] [duration] [component]
#        (default 20000 beads, 60 ms, dem_lammps.device; dem.device runs maic's engine)
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
MAIC=${MAIC:-$SRC/build/maic}
N=${1:-20000}
DURATION=${2:-60 ms}
COMPONENT=${3:-dem_lammps.device}
TIME=/usr/bin/time
[[ -x $TIME ]] || { echo "needs GNU time (apt-get install time)" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# the box holds the beads loosely in its bottom half: side L with N (2R)^3 / 0.3 = L^2 (L / 2)
side=$(awk -v n="$N" 'BEGIN { printf "%.4g", (2 * n * 1e-9 / 0.3) ^ (1 / 3) }')
workflow() {  # stream(true|false)
  cat <<YAML
maic: 1
name: stream-memory
seed: 1
nodes:
  bed:
    plugin: $COMPONENT
    params:
      box: {x: $side, y: $side, z: $(awk -v s="$side" 'BEGIN { print 2 * s }')}
      species:
        - {name: glass, count: $N, radius: 0.5 mm, density: 2500, youngs_modulus: 10 MPa,
           poisson_ratio: 0.3, restitution: 0.6, friction: 0.4}
      contact_model: hertz_mindlin
      wall_youngs_modulus: 10 MPa
      wall_poisson_ratio: 0.3
      gravity: 9.81 m/s^2
      insert_height: $side
      settle: 0 s
      duration: $DURATION
      time_step: 0      # automatic: collision time / 25
      sample_every: 10 ms
      collision_stream: $1
YAML
}
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg); $N beads, box side $side m, $DURATION, $COMPONENT"
printf '| collision_stream | collisions | wall time (s) | peak memory (MB) | file (MB) |\n|---|---:|---:|---:|---:|\n'
for stream in false true; do
  workflow $stream >"$tmp/w.yaml"
  $TIME -f "%e %M" -o "$tmp/time" "$MAIC" run "$tmp/w.yaml" -o "$tmp/out_$stream" --no-cache -q \
    >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
  rows=$(grep -o 'bed.collisions: table, [0-9]* rows' "$tmp/log" | awk '{print $3}')
  file=$tmp/out_$stream/bed.collisions.h5
  if [[ -f $file ]]; then
    rows=$(h5dump -a /collisions/rows "$file" | awk -F'"' '/\(0\)/ {print $2}')
    size=$(du -m "$file" | cut -f1)
  else size=-; fi
  read -r wall kb <"$tmp/time"
  echo "| $stream | $rows | $wall | $((kb / 1024)) | $size |"
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
