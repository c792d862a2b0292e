#!/usr/bin/env bash
# Issue 7's benchmark: the 16-instance md.critical_velocity sweep of bench/mpi/vcrit_sweep.yaml,
# wall time of the whole run (no cache) in four layouts on this machine:
#   1x1   maic run -j 1 -t 1              one instance at a time, 1 OpenMP thread
#   1x2   maic run -j 1 -t 2              one instance at a time, 2 OpenMP threads
#   j2    maic run -j 2 -t 2              two instances at once in one process, 1 thread each
#   mpi2  mpirun -np 3 maic run           rank 0 schedules; 2 worker ranks x 1 thread
# REPS repetitions, the layouts alternating within each; median; ratios to 1x1. Checks that the
# MPI run's datasets equal the j2 run's (same instances, same thread counts).
#   BUILD=build REPS=3 bench/mpi/sweep_bench.sh
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${BUILD:-$SRC/build}
REPS=${REPS:-3}
MAIC=$BUILD/maic
WF=$SRC/bench/mpi/vcrit_sweep.yaml
WORK=$(mktemp -d /tmp/maic-mpi-bench.XXXXXX)
load() { cut -d' ' -f1-3 /proc/loadavg; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
wall() {  # label command...: prints the wall seconds
  local label=$1 t0 t1
  shift
  t0=$(date +%s.%N)
  "$@" >"$WORK/$label.log" 2>&1 || { echo "failed: $*" >&2; tail "$WORK/$label.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b-a}'
}
declare -A T
echo "load before: $(load)" >&2
for r in $(seq 1 "$REPS"); do
  T[1x1]+=" $(wall 1x1 "$MAIC" run "$WF" -o "$WORK/o11" -j 1 -t 1 --no-cache -q)"
  T[1x2]+=" $(wall 1x2 "$MAIC" run "$WF" -o "$WORK/o12" -j 1 -t 2 --no-cache -q)"
  T[j2]+=" $(wall j2 "$MAIC" run "$WF" -o "$WORK/oj2" -j 2 -t 2 --no-cache -q)"
  T[mpi2]+=" $(wall mpi2 mpirun --allow-run-as-root --oversubscribe -np 3 "$MAIC" run "$WF" \
               -o "$WORK/ompi" --no-cache -q)"
  echo "repetition $r: ${T[1x1]##* } ${T[1x2]##* } ${T[j2]##* } ${T[mpi2]##* } s (load $(load))" >&2
done
h5diff "$WORK/oj2/results.h5" "$WORK/ompi/results.h5" /nodes >/dev/null &&
  same="identical" || same="DIFFERENT"
b=$(echo "${T[1x1]}" | median)
echo "| layout | wall [s] (median of $REPS) | speed-up vs 1 rank x 1 thread |"
echo "|---|---:|---:|"
for k in 1x1 1x2 j2 mpi2; do
  m=$(echo "${T[$k]}" | median)
  awk -v k="$k" -v m="$m" -v b="$b" 'BEGIN{
    n["1x1"]="1 rank x 1 thread"; n["1x2"]="1 rank x 2 threads"; n["j2"]="1 process, 2 instances at once";
    n["mpi2"]="mpirun -np 3: 2 worker ranks x 1 thread";
    printf "| %s | %.1f | %.2f |\n", n[k], m, b/m}'
done
echo "(MPI datasets vs the -j 2 -t 2 run: $same; load after: $(load); logs in $WORK)"
