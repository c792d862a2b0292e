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
OMP_NUM_THREADS=1 "$BENCH" maic "$N" "$STEPS"
"$BENCH" lammps "$N" "$STEPS"
OMP_NUM_THREADS=2 "$BENCH" maic "$N" "$STEPS" | sed 's/ranks=1/threads=2/'
mpirun --allow-run-as-root -np 2 "$BENCH" lammps "$N" "$STEPS"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
