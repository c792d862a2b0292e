#!/usr/bin/env bash
# Side-by-side: maic MD engine vs GROMACS (Debian `gromacs`, `gmx`, mixed precision) on the bulk LJ
# anchor: 32,000 atoms, fcc 20^3 at rho* = 0.8442, T* = 3.0 start, rc 2.5 sigma (shifted), NVE,
# dt 0.005 tau. maic runs `maic_bench_md bulk 20 NSTEPS` (the bulk row of compare_lammps.sh);
# GROMACS runs the decks in bench/md/decks/gromacs (bulk.mdp, bulk.top, make_bulk_gro.py), which
# say in their headers how they match bench/md/decks/in.md_bulk.
# Usage: bench/md/compare_gromacs.sh [path/to/maic_bench_md] (default: build/bench/md/maic_bench_md)
#   NSTEPS=n (default 1000)   QUICK=1: 1/10 of NSTEPS   REPEAT=n (default 3): maic and GROMACS
#   interleaved, n times each at 1 and 2 threads; medians are printed.   GMX=... (default gmx)
# LAMMPS (`lmp -sf opt` on bench/md/decks/in.md_bulk, the bulk row of compare_lammps.sh) runs
# interleaved with both when `lmp` is on PATH (LMP=... to choose it; LMP= to skip it), so the bulk
# deck's three codes are measured side by side in one run.
# Each run has its own temporary folder. µs/atom-step: maic prints it (wall time of Simulation::run);
# GROMACS: see gromacs() below.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BENCH=$(realpath "${1:-$SRC/build/bench/md/maic_bench_md}")  # the runs cd into their folders
DECKS=$SRC/bench/md/decks/gromacs
GMX=${GMX:-gmx}
LMP=${LMP-lmp}
command -v "$LMP" >/dev/null 2>&1 || LMP=
NSTEPS=${NSTEPS:-1000}
[[ "${QUICK:-0}" == 1 ]] && NSTEPS=$((NSTEPS / 10))
CELLS=20 ATOMS=32000
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# Coordinates and run input, once. grompp gives exactly one warning, which -maxwarn 1 accepts:
# comm-mode = None (no centre-of-mass motion removal), chosen because maic and LAMMPS fix nve
# remove none either. Any other warning stops the script.
python3 "$DECKS/make_bulk_gro.py" "$tmp/bulk.gro" >/dev/null
if ! "$GMX" -quiet grompp -f "$DECKS/bulk.mdp" -c "$tmp/bulk.gro" -p "$DECKS/bulk.top" \
    -o "$tmp/bulk.tpr" -po "$tmp/mdout.mdp" -maxwarn 1 >"$tmp/grompp.txt" 2>&1 ||
  [[ $(grep -c '^WARNING' "$tmp/grompp.txt") != 1 ]] ||
  ! grep -q 'center of mass motion removal' "$tmp/grompp.txt"; then
  cat "$tmp/grompp.txt" >&2; echo "grompp failed or warned about something unexpected" >&2; exit 1
fi

# GROMACS, one run -> µs/atom-step. -resethway resets the time and cycle counters at step
# NSTEPS/2, so md.log's "Time: ... Wall t" covers only the second half (no start-up, no first
# list build). The number of steps in that half is the call count of the "Force" row of the
# log's cycle table (one force evaluation per step; 501 for -nsteps 1000, as step 500 and step
# 1000 are both computed), so wall / (atoms * Force calls) is the cost of one atom-step.
# -ntmpi 1: one thread-MPI rank (no domain decomposition), -ntomp T OpenMP threads, -nb cpu,
# -pin on (maic: OMP_PROC_BIND=true), -noconfout: no final coordinates written.
# Debian's binary is built with RDTSCP timing and refuses to start on a CPU whose CPUID hides the
# rdtscp flag (some VMs do, although the instruction runs): there, gromacs_shim/rdtscp_feature.cpp
# is built and preloaded, which only adds that flag to what GROMACS detects.
PRELOAD=
if ! grep -qw rdtscp /proc/cpuinfo; then
  g++ -O2 -shared -fPIC -o "$tmp/rdtscp_feature.so" "$SRC/bench/md/gromacs_shim/rdtscp_feature.cpp" -ldl
  PRELOAD=$tmp/rdtscp_feature.so
  echo "this CPU hides rdtscp: mdrun runs with bench/md/gromacs_shim/rdtscp_feature.cpp preloaded"
fi
gromacs() {
  local t=$1 d; d=$(mktemp -d "$tmp/gromacs.$t.XXXX")
  if ! (cd "$d" && LD_PRELOAD=$PRELOAD "$GMX" -quiet mdrun -s "$tmp/bulk.tpr" -deffnm md -ntmpi 1 -ntomp "$t" -nb cpu \
      -pin on -nsteps "$NSTEPS" -resethway -noconfout) >"$d/out.txt" 2>&1; then
    tail -20 "$d/out.txt" >&2
    grep -qi rdtscp "$d/out.txt" && echo "gmx stops because this CPU does not report rdtscp" >&2
    return 1
  fi
  awk -v n=$ATOMS '$1 == "Force" && NF >= 6 && calls == "" {calls = $4} $1 == "Time:" {wall = $3}
    END {if (calls > 0 && wall > 0) printf "%.4f\n", 1e6 * wall / (n * calls); else exit 1}' "$d/md.log"
  awk '$1 == "Force" && NF >= 6 {print $4; exit}' "$d/md.log" >"$tmp/timed_steps"
}
ours() {  # threads -> µs/atom-step
  local t=$1 d; d=$(mktemp -d "$tmp/maic.$t.XXXX")
  (cd "$d" && OMP_NUM_THREADS=$t OMP_PROC_BIND=true "$BENCH" bulk $CELLS "$NSTEPS") |
    awk '{for (i = 1; i <= NF; i++) if ($i == "us_per_atom_step") v = $(i + 1)} END {if (v == "") exit 1; print v}'
}

lammps() {  # ranks -> µs/atom-step (LAMMPS's "Loop time" over atoms x steps)
  local np=$1 d; d=$(mktemp -d "$tmp/lammps.$np.XXXX")
  cp "$SRC/bench/md/decks/in.md_bulk" "$d/"
  local cmd=("$LMP" -in in.md_bulk -var NSTEPS "$NSTEPS" -sf opt -log none -echo none -screen out.txt)
  (cd "$d" && if [[ $np == 1 ]]; then "${cmd[@]}"; else
    mpirun --allow-run-as-root -np "$np" "${cmd[@]}"; fi) >/dev/null 2>&1
  awk '/^Loop time of/ {print 1e6*$4/($9*$12)}' "$d/out.txt"
}

median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
"$GMX" --version 2>/dev/null | awk -F': *' '/^GROMACS version/ {v=$2} /^Precision/ {p=$2}
  /^SIMD instructions/ {s=$2} END {printf "GROMACS %s, %s precision, SIMD %s\n", v, p, s}'
echo "start: $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "load average at start: $(load)"
m1=() m2=() g1=() g2=() l1=() l2=()
for ((r = 0; r < ${REPEAT:-3}; r++)); do
  m1+=("$(ours 1)"); g1+=("$(gromacs 1)"); [[ -n "$LMP" ]] && l1+=("$(lammps 1)")
  m2+=("$(ours 2)"); g2+=("$(gromacs 2)"); [[ -n "$LMP" ]] && l2+=("$(lammps 2)")
done
printf '| case | atoms | steps | maic 1 thr | GROMACS 1 thr | maic/GROMACS (1) | maic 2 thr | GROMACS 2 thr | maic/GROMACS (2) |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
awk -v a=$ATOMS -v s="$NSTEPS" -v m1="$(median "${m1[@]}")" -v m2="$(median "${m2[@]}")" \
  -v g1="$(median "${g1[@]}")" -v g2="$(median "${g2[@]}")" \
  'BEGIN{printf "| bulk 32k | %d | %d | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |\n", a,s,m1,g1,m1/g1,m2,g2,m2/g2}'
echo "µs per atom-step, medians of ${REPEAT:-3}; GROMACS timed $(cat "$tmp/timed_steps") of $NSTEPS steps (-resethway)."
echo "runs: maic 1 thr ${m1[*]}; GROMACS 1 thr ${g1[*]}; maic 2 thr ${m2[*]}; GROMACS 2 thr ${g2[*]}"
if [[ -n "$LMP" ]]; then
  printf '\n| case | maic 1 thr | LAMMPS -sf opt 1 rank | maic/LAMMPS (1) | maic 2 thr | LAMMPS 2 ranks | maic/LAMMPS (2) | maic speedup 2/1 |\n'
  printf '|---|---|---|---|---|---|---|---|\n'
  awk -v m1="$(median "${m1[@]}")" -v m2="$(median "${m2[@]}")" -v l1="$(median "${l1[@]}")" \
    -v l2="$(median "${l2[@]}")" 'BEGIN{printf "| bulk 32k | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f | %.2f |\n",
      m1,l1,m1/l1,m2,l2,m2/l2,m1/m2}'
  echo "runs: LAMMPS 1 rank ${l1[*]}; LAMMPS 2 ranks ${l2[*]}"
fi
kernel=$(OMP_NUM_THREADS=1 "$BENCH" bulk 6 1 | awk '{for (i = 1; i <= NF; i++) if ($i == "kernel") print $(i + 1)}')
echo "maic kernel: $kernel (MAIC_MD_KERNEL to choose; bench/md/md_bench.cpp)"
echo "load average at end: $(load) ($(date -u '+%H:%M UTC'))"
