#!/usr/bin/env bash
# Wall and CPU time of two builds of the DEM engine, run alternately on the same machine: the
# ratio new/old of a refactoring that should not change the speed (docs/performance.md).
#   OLD=dir NEW=dir [REPS=7] [SETTLE=150000] [NTIME=60000] [MIX_DURATION=0.03] compare_builds.sh
# OLD and NEW hold maic_bench_dem and maic_bench_dem_mixture (copies of build/bench/dem of each
# version). Cases, one thread each:
#   small:   the 1050 spheres of bench/dem/decks/gen_packing.py (Hertz–Mindlin), settled by OLD
#            for SETTLE steps and written to a data file, then NTIME timed steps;
#   mixture: maic_bench_dem_mixture (Walton–Braun, collision log, the field from t = 0.02 s) for
#            MIX_DURATION simulated seconds from the insertion.
# Within a repetition the two builds run back to back, in an order that alternates, so that a
# change of the machine's load hits both. Prints every run, then per case the medians of the
# wall and CPU times, and the median and range of the repetitions' ratios new/old (the pair of
# runs of a repetition saw about the same load), with the load average before and after.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
OLD=$(cd "${OLD:?OLD=dir with the old binaries}" && pwd)
NEW=$(cd "${NEW:?NEW=dir with the new binaries}" && pwd)
REPS=${REPS:-7}
SETTLE=${SETTLE:-150000}
NTIME=${NTIME:-60000}
MIX_DURATION=${MIX_DURATION:-0.03}
WORK=$(mktemp -d /tmp/dem-builds.XXXXXX)
cd "$WORK"
python3 "$SRC/bench/dem/decks/gen_packing.py" --out data.dem_small >/dev/null
"$OLD/maic_bench_dem" data.dem_small "$SETTLE" 0 --write data.small_settled 1 >/dev/null
load() { cut -d' ' -f1-3 /proc/loadavg; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" | tail -1; }

declare -A ALL LAST
run() {  # build-name dir case
  local out
  if [ "$3" = small ]; then
    out=$("$2/maic_bench_dem" data.small_settled 0 "$NTIME" 1 | grep '^threads=1 ')
    LAST[$1_small_wall]=$(echo "$out" | field us_per_particle_step)
    LAST[$1_small_cpu]=$(echo "$out" | field cpu_us_per_particle_step)
  else
    out=$("$2/maic_bench_dem_mixture" --duration "$MIX_DURATION" --t-on 0.02 --threads 1 |
      grep '^total ')
    LAST[$1_mixture_wall]=$(echo "$out" | field wall)
    LAST[$1_mixture_cpu]=$(echo "$out" | field cpu)
  fi
  for k in wall cpu; do ALL[$1_$3_$k]+=" ${LAST[$1_$3_$k]}"; done
  echo "$1 $3: $(echo "$out" | grep -o 'hash=[0-9a-f]*') $(echo "$out" |
    grep -o 'us_per_particle_step=[^ ]*\|wall=[^ ]*\|cpu=[^ ]*' | tr '\n' ' ')(load $(load))"
}
l0=$(load)
for r in $(seq "$REPS"); do
  for c in small mixture; do
    if [ $((r % 2)) = 1 ]; then
      run old "$OLD" "$c"
      run new "$NEW" "$c"
    else
      run new "$NEW" "$c"
      run old "$OLD" "$c"
    fi
    for k in wall cpu; do
      ALL[ratio_${c}_$k]+=" $(python3 -c "print(f'{${LAST[new_${c}_$k]}/${LAST[old_${c}_$k]}:.4f}')")"
    done
  done
done
echo
echo "| case | time | old (median) | new (median) | new/old of the medians | new/old per repetition: median (range) |"
echo "|---|---|---|---|---|---|"
for c in small mixture; do
  for k in wall cpu; do
    o=$(echo "${ALL[old_${c}_$k]}" | median)
    n=$(echo "${ALL[new_${c}_$k]}" | median)
    r=${ALL[ratio_${c}_$k]}
    range=$(echo "$r" | tr ' ' '\n' | grep -v '^$' | sort -g | sed -n '1p;$p' | paste -sd- -)
    echo "| $c | $k | $o | $n | $(python3 -c "print(f'{$n/$o:.3f}')") | $(echo "$r" | median) ($range) |"
  done
done
echo "(small: us per particle-step; mixture: s; median of $REPS; load average before: $l0," \
  "after: $(load))"
