#!/usr/bin/env bash
# Our DEM engine (Hertz–Mindlin, LIGGGHTS damping form; bench/dem/dem_bench.cpp) vs LIGGGHTS 3.8
# (Debian `liggghts`, deck bench/dem/decks/in.dem_liggghts) on contact-dominated, non-magnetic beds:
#   small_settled: the 1050 spheres of the thesis mixture (50 x 2.36 mm at 4700 + 1000 x 200 um
#                  at 1190 in 2.5 x 2.5 x 6 cm) settled at rest by our engine for SETTLE steps and
#                  written to a data file, from which BOTH codes time NTIME steps;
#   dense_20000:   25 x 25 x 32 touching simple-cubic lattice of 200 um spheres (the anchors'
#                  dense case), NDENSE steps;
#   dense_50000:   50 x 50 x 20 lattice of 200 um spheres (the 50,000-sphere box), N50K steps.
# Same material (E 5e6 Pa, nu 0.3, e 0.8, mu 0.5), walls, gravity, skin 1e-4 m, dt 1e-6 s.
# Ours at 1 and 2 OpenMP threads (OMP_WAIT_POLICY as in the environment), LIGGGHTS at 1 and 2 MPI
# ranks. Each timing is the median of REPS runs, the two codes alternating within a repetition;
# us per particle-step, wall clock of the timed loop (LIGGGHTS: its "Loop time", which leaves out
# its setup, the list build and the forces of step 0; ours therefore after one untimed step,
# maic_bench_dem --untimed-setup, which holds our list build and first forces). The load
# average is printed with the table and after each repetition.
#   BUILD=build-dir SETTLE=1000000 NTIME=20000 NDENSE=2000 N50K=500 REPS=3 compare_liggghts.sh
# SETTLED=file reuses a settled bed (data.small_settled of an earlier run) instead of settling.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
DECKS=$SRC/bench/dem/decks
# an absolute path: the script works in a scratch folder
BUILD=$(cd "${BUILD:-$SRC/build}" && pwd)
SETTLE=${SETTLE:-1000000}
NTIME=${NTIME:-20000}
NDENSE=${NDENSE:-2000}
N50K=${N50K:-500}
REPS=${REPS:-3}
WORK=$(mktemp -d /tmp/dem-vs-liggghts.XXXXXX)
cd "$WORK"
cp "$DECKS/gen_packing.py" "$DECKS/in.dem_liggghts" .
python3 gen_packing.py --out data.dem_small >/dev/null
python3 gen_packing.py --out data.dem_dense --sc 25,25,32 --lz 0.012 >/dev/null
python3 gen_packing.py --out data.dem_50k --sc 50,50,20 --lz 0.0045 >/dev/null
# 'lost ignore': LIGGGHTS may lose a small sphere through a wall in the first settling steps
sed -e 's/lost error/lost ignore/' in.dem_liggghts >in.bench

BIN=$BUILD/bench/dem/maic_bench_dem
cmake --build "$BUILD" --target maic_bench_dem maic_core_round_trip >/dev/null
# the cache-line round trip between the two cores (bench/machine/core_round_trip.cpp): what every
# barrier and shared line costs, seen to vary between runs on the VMs
round_trip() { "$BUILD/bench/maic_core_round_trip" 0 1 | awk '{print $2}'; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

if [ -n "${SETTLED:-}" ]; then  # a bed settled by an earlier run (its data.small_settled)
  cp "$SETTLED" data.small_settled
  echo "settle: from $SETTLED" >settle.log
else
  echo "settling the 1050 bed for $SETTLE steps (load $(load))" >&2
  "$BIN" data.dem_small "$SETTLE" 0 --write data.small_settled | tee settle.log >&2
fi

declare -A ALL
ours() {  # case data ntime: one run at 1 and 2 threads
  "$BIN" "$2" 0 "$3" --untimed-setup 1 2 | tee -a "ours_$1.log" >&2
  for t in 1 2; do
    ALL[ours_$1_$t]+=" $(grep "^threads=$t " "ours_$1.log" | tail -1 | sed 's/.* us_per_particle_step=\([^ ]*\).*/\1/')"
  done
}
lig() {  # case data ntime nparticles rep: one run at 1 and 2 ranks
  for np in 1 2; do
    if [ "$np" = 1 ]; then run=(liggghts); else run=(mpirun --allow-run-as-root --oversubscribe -np 2 liggghts); fi
    "${run[@]}" -in in.bench -log "lig_$1_${np}_$5.log" -var DATA "$2" -var NSTEPS "$3" \
      >/dev/null 2>&1 || { echo "liggghts failed ($1, $np)"; tail "lig_$1_${np}_$5.log"; exit 1; }
    loop=$(grep "^Loop time of" "lig_$1_${np}_$5.log" | tail -1 | awk '{print $4}')
    echo "liggghts $1 ranks=$np loop=$loop s" >&2
    ALL[lig_$1_$np]+=" $(python3 -c "print(f'{$loop/($3*$4)*1e6:.4f}')")"
  done
}
# the two codes alternate within each repetition, so that a change of load hits both
l0=$(load)
rt0=$(round_trip)
for r in $(seq "$REPS"); do
  ours small data.small_settled "$NTIME"
  lig small data.small_settled "$NTIME" 1050 "$r"
  ours dense data.dem_dense "$NDENSE"
  lig dense data.dem_dense "$NDENSE" 20000 "$r"
  ours d50k data.dem_50k "$N50K"
  lig d50k data.dem_50k "$N50K" 50000 "$r"
  echo "repetition $r done (load $(load))" >&2
done
l1=$(load)
rt1=$(round_trip)
declare -A US
for k in "${!ALL[@]}"; do US[$k]=$(echo "${ALL[$k]}" | median); done

echo
grep -h '^settle' settle.log
echo "| case | ours 1 thr | ours 2 thr | LIGGGHTS 1 rank | LIGGGHTS 2 ranks | ours/LIGGGHTS 1 | ours/LIGGGHTS 2 |"
echo "|---|---|---|---|---|---|---|"
for c in small dense d50k; do
  r1=$(python3 -c "print(f'{${US[ours_${c}_1]}/${US[lig_${c}_1]}:.2f}')")
  r2=$(python3 -c "print(f'{${US[ours_${c}_2]}/${US[lig_${c}_2]}:.2f}')")
  echo "| $c | ${US[ours_${c}_1]} | ${US[ours_${c}_2]} | ${US[lig_${c}_1]} | ${US[lig_${c}_2]} | $r1 | $r2 |"
done
echo "(us per particle-step, wall clock, median of $REPS; contacts per particle in $WORK/ours_*.log;"
echo " load average before: $l0, after: $l1; OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset};"
echo " core round trip before: $rt0 ns, after: $rt1 ns)"
# On a machine whose second core is at times shared (a VM), one slow repetition moves a median
# of three: every repetition, and the ratio of the fastest of each code, are printed too.
echo
echo "| case | ours/LIGGGHTS 1, fastest of each | ours/LIGGGHTS 2, fastest of each | every repetition (ours 1, ours 2, LIGGGHTS 1, LIGGGHTS 2) |"
echo "|---|---|---|---|"
minimum() { tr ' ' '\n' | grep -v '^$' | sort -g | head -1; }
for c in small dense d50k; do
  m1=$(python3 -c "print(f'{$(echo "${ALL[ours_${c}_1]}" | minimum)/$(echo "${ALL[lig_${c}_1]}" | minimum):.2f}')")
  m2=$(python3 -c "print(f'{$(echo "${ALL[ours_${c}_2]}" | minimum)/$(echo "${ALL[lig_${c}_2]}" | minimum):.2f}')")
  echo "| $c | $m1 | $m2 |${ALL[ours_${c}_1]};${ALL[ours_${c}_2]};${ALL[lig_${c}_1]};${ALL[lig_${c}_2]} |"
done
