#!/usr/bin/env bash
# Issue 16: the core under AddressSanitizer + UndefinedBehaviorSanitizer, and the fuzzers.
# Builds build-san with clang-14 (-DMAIC_FUZZ=ON: ASan + UBSan + libFuzzer's coverage in
# everything maic compiles), then runs in it
#   1. the ctest label `core` (the framework's own tests: workflows, units, YAML, designs, the
#      executor, the cache, the HDF5 store, the CLI) and the io plugin's tests;
#   2. each libFuzzer target for FUZZ_SECONDS (default 20) (scripts/fuzz.sh).
# Trimmed for CI time: the physics plugins' engine and plugin tests are not run under the
# sanitizers (compute-bound, 5-20x longer instrumented; they run in the normal build), and the
# bad-workflow corpus (it needs every physics plugin built) only with SAN_FULL=1.
# Usage: scripts/test_sanitizers.sh  (as root or with sudo; SAN_BUILD_DIR to move the build;
#        FUZZ_SECONDS per fuzz target; SAN_FULL=1 for the whole corpus)
set -euo pipefail
cd "$(dirname "$0")/.."
B=${SAN_BUILD_DIR:-build-san}
for p in clang-14 libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ -n "${missing[*]:-}" ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# No Python module here: an instrumented extension does not load into Debian's python3.
if [ ! -f "$B/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DMAIC_FUZZ=ON -DMAIC_BUILD_BENCH=OFF -DMAIC_WITH_MPI=OFF -DMAIC_WITH_PYTHON=OFF >/dev/null
fi
# maic, the core's and io's tests, the test plugins and the fuzz targets; with SAN_FULL=1 also
# every physics plugin, which the bad-workflow corpus validates against (3-4 more minutes of
# build; their own test suites are not built either way)
targets=(maic maic_core_tests maic_io_tests maic_plugin_testkit maic_plugin_bad_abi
  maic_plugin_baddefault maic_plugin_no_entry test_plugin_dup_A test_plugin_dup_B maic_plugin_io
  fuzz_units fuzz_workflow fuzz_csv fuzz_stored)
exclude=(-E 'BadWorkflows\.')
if [ "${SAN_FULL:-0}" = 1 ]; then
  targets+=(maic_plugin_coating maic_plugin_dem maic_plugin_impact maic_plugin_md maic_plugin_uq)
  exclude=()
fi
cmake --build "$B" --parallel "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$B" --output-on-failure --parallel "$(nproc)" -L '^(core|io)$' -LE long \
  "${exclude[@]}"
scripts/fuzz.sh "$B" "${FUZZ_SECONDS:-20}"
