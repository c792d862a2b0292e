#!/usr/bin/env bash
# Sets up (dependencies + build), runs the end-to-end coating prediction
# (workflows/maic_pmma_alumina.yaml at its small default size) into ./out, and prints the
# coating times and the coating quality Q(t). Another workflow: scripts/quickstart.sh FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
WORKFLOW=${1:-workflows/maic_pmma_alumina.yaml}
MAIC=./"${BUILD_DIR:-build}"/maic
"$MAIC" run "$WORKFLOW" -o out
if [ "$WORKFLOW" = workflows/maic_pmma_alumina.yaml ]; then
  echo
  echo "== coating time by contact-area accumulation (thesis sec. 4.4.1) and by kinetic theory"
  "$MAIC" show out coating_time.coating_time
  "$MAIC" show out kinetic.coating_time
  echo
  echo "== coating quality Q(t) (Alonso, thesis sec. 4.4.2): Maugis-Dugdale bonds, then Rogers-Reed"
  "$MAIC" show out quality.quality
  "$MAIC" show out quality_rogers.quality
  echo
  echo "Everything is in out/results.h5 (maic show out; maic report out)."
fi
