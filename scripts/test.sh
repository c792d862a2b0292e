#!/usr/bin/env bash
# Sets up (dependencies + build) and runs the whole test suite with ctest, then the core under
# the sanitizers and the fuzzers (scripts/test_sanitizers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" -LE long "$@"
# The core under ASan + UBSan and the fuzzers for 20 s each (issue 16; docs/reliability.md):
# a second build, build-san, with clang-14. MAIC_SANITIZERS=0 skips it.
if [ "${MAIC_SANITIZERS:-1}" != 0 ]; then
  scripts/test_sanitizers.sh
fi
