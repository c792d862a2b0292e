#!/usr/bin/env bash
# A bed of N beads (bench/dem_lammps/scale_bench.cpp) on maic's engine (1 and 2 threads) and on
# LAMMPS's library (1 and 2 MPI ranks), interleaved, one run each: time per particle-step and
# peak memory per sphere (docs/scaling.md).
# Usage: bench/dem_lammps/scale.sh [N] [steps]   (default 100000 beads, 200 steps)
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BENCH=${BENCH:-$SRC/build/bench/dem_lammps/maic_bench_dem_lammps}
N=${1:-100000}
STEPS=${2:-200}
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
# The two CPUs alone, one after the other: on these VMs one is at times much slower than the
# other (shared with other guests), which bounds any two-rank or two-thread speed-up below.
for cpu in 0 1; do
  OMP_NUM_THREADS=1 taskset -c $cpu "$BENCH" maic "$N" "$STEPS" |
    awk -v c=$cpu '{for (i = 1; i <= NF; i++) if ($i ~ /^us_per_particle_step=/) print "cpu " c " alone (maic, 1 thread): " substr($i, 22) " us"}'
done
# one core: pinned to cpu 0 (the two ranks of mpirun are bound one to each core)
OMP_NUM_THREADS=1 taskset -c 0 "$BENCH" maic "$N" "$STEPS"
taskset -c 0 "$BENCH" lammps "$N" "$STEPS"
OMP_NUM_THREADS=2 "$BENCH" maic "$N" "$STEPS" | sed 's/ranks=1/threads=2/'
mpirun --allow-run-as-root -np 2 "$BENCH" lammps "$N" "$STEPS"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
