#!/usr/bin/env bash
# Side-by-side: maic MD engine vs LAMMPS (Debian `lammps`, /usr/bin/lmp) on the anchor systems
# (decks in bench/md/decks; rc 2.5, skin 0.3, dt 0.005, NVE), 1 and 2 threads / MPI ranks.
# Usage: bench/md/compare_lammps.sh [path/to/maic_bench_md] (default: build/bench/md/maic_bench_md)   (QUICK=1: 1/10 of the steps)
# REPEAT=n (default 3): each case runs n times, maic and LAMMPS interleaved; medians are printed.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BENCH=${1:-$SRC/build/bench/md/maic_bench_md}
DECKS=$SRC/bench/md/decks
LMP=${LMP:-lmp}
q() { if [[ "${QUICK:-0}" == 1 ]]; then echo $(( $1 / 10 )); else echo "$1"; fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp "$DECKS"/in.md_spheres "$DECKS"/in.md_bulk "$tmp"/

lammps() {  # ranks sf deck vars... -> us/atom-step
  local np=$1 sf=$2 deck=$3; shift 3
  local cmd=("$LMP" -in "$deck" -log none -screen none -echo none "$@")
  [[ -n "$sf" ]] && cmd+=(-sf "$sf")
  (cd "$tmp" && if [[ $np == 1 ]]; then "${cmd[@]}" -screen out.txt; else
    mpirun --allow-run-as-root -np "$np" "${cmd[@]}" -screen out.txt; fi) >/dev/null 2>&1
  awk '/^Loop time of/ {print 1e6*$4/($9*$12)}' "$tmp/out.txt"
}
ours() {  # threads args... -> us/atom-step
  local t=$1; shift
  OMP_NUM_THREADS=$t OMP_PROC_BIND=true "$BENCH" "$@" | awk '{for(i=1;i<=NF;i++) if($i=="us_per_atom_step") print $(i+1)}'
}

median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
echo "load average at start: $(load)"
printf '| case | atoms | steps | maic 1 thr | LAMMPS 1 rank | maic/LAMMPS (1) | maic 2 thr | LAMMPS 2 ranks | maic/LAMMPS (2) | maic speedup 2/1 |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
row() {  # name atoms steps sf "lammps deck+vars" -- ours args
  local name=$1 atoms=$2 steps=$3 sf=$4; shift 4
  local lv=() ov=()
  while [[ $1 != -- ]]; do lv+=("$1"); shift; done; shift; ov=("$@")
  local m1=() m2=() l1=() l2=() r
  for ((r = 0; r < ${REPEAT:-3}; r++)); do
    m1+=("$(ours 1 "${ov[@]}")"); l1+=("$(lammps 1 "$sf" "${lv[@]}")")
    m2+=("$(ours 2 "${ov[@]}")"); l2+=("$(lammps 2 "$sf" "${lv[@]}")")
  done
  m1=$(median "${m1[@]}"); m2=$(median "${m2[@]}"); l1=$(median "${l1[@]}"); l2=$(median "${l2[@]}")
  awk -v n="$name" -v a="$atoms" -v s="$steps" -v m1="$m1" -v m2="$m2" -v l1="$l1" -v l2="$l2" \
    'BEGIN{printf "| %s | %d | %d | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f | %.2f |\n",
      n,a,s,m1,l1,m1/l1,m2,l2,m2/l2,m1/m2}'
}
S1=$(q 20000); S2=$(q 2000); S3=$(q 1000)
# What two cores give at all: one-thread runs of the small deck alone and two at once. On a VM
# whose two vCPUs share a physical core (or its caches) with other guests, two copies run slower
# than one, and no code can scale beyond that ratio; it is printed with the tables.
on_cpu() {  # cpu -> us/atom-step of a one-thread run of the small deck pinned to that cpu
  OMP_NUM_THREADS=1 taskset -c "$1" "$BENCH" spheres 3.93 9 "$S1" |
    awk '{for(i=1;i<=NF;i++) if($i=="us_per_atom_step") print $(i+1)}'
}
# The cache-line round trip between the two cores (bench/machine/core_round_trip.cpp), if built:
# what every barrier and shared line costs, seen to vary between runs on the VMs
RT=$(dirname "$BENCH")/../maic_core_round_trip
round_trip() { if [[ -x $RT ]]; then "$RT" 0 1 | awk '{print "core round trip:", $2, "ns"}'; fi; }
capacity() {
  round_trip
  local alone pair
  alone=$(on_cpu 0)
  pair=$( (on_cpu 0 >"$tmp/c0") & on_cpu 1; wait; cat "$tmp/c0")
  echo $alone $pair | awk '{printf "two cores: one 1-thread run alone %.3f us/atom-step, two at once %.3f and %.3f: capacity %.2f of 2\n", $1, $2, $3, 2 * $1 / (($2 + $3) / 2)}'
}
capacity
row "2x1004 collision" 2008 "$S1" "" in.md_spheres -var NSTEPS "$S1" -- spheres 3.93 9 "$S1"
row "2x25096 collision" 50192 "$S2" "" in.md_spheres -var R 11.44 -var SHIFT 24 -var NSTEPS "$S2" -- spheres 11.44 24 "$S2"
row "bulk 32k (LAMMPS -sf opt)" 32000 "$S3" opt in.md_bulk -var NSTEPS "$S3" -- bulk 20 "$S3"
kernel=$(OMP_NUM_THREADS=1 "$BENCH" bulk 6 1 | awk '{for (i = 1; i <= NF; i++) if ($i == "kernel") print $(i + 1)}')
echo "maic kernel: $kernel (MAIC_MD_KERNEL to choose; bench/md/md_bench.cpp)"
capacity
echo "load average at end: $(load)"
