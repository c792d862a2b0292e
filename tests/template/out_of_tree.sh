#!/usr/bin/env bash
# The installed maic package, used the way a plugin author uses it:
#   out_of_tree.sh <maic-source-dir> <maic-build-dir> <scratch-dir>
# installs the (already built) maic build tree into <scratch>/prefix, builds plugins/template
# against it out of tree, lists and runs its components with the installed maic, checks the
# numbers in results.h5, and checks that the installed maic finds the plugins installed beside
# it, even after the prefix is moved. <scratch> is created and removed (MAIC_KEEP_SCRATCH=1 keeps
# it).
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: $0 <maic-source-dir> <maic-build-dir> <scratch-dir>" >&2
  exit 2
fi
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
scratch=$3
cmake=${CMAKE:-cmake}
marker=.maic-out-of-tree-scratch

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "--- $*"; }

# The scratch dir is ours only if it is new or carries our marker: never remove anything else.
case $scratch in
  "" | / | "$src" | "$build") fail "refusing scratch dir '$scratch'" ;;
esac
if [[ -e $scratch ]]; then
  [[ -f $scratch/$marker || -z $(ls -A -- "$scratch") ]] ||
    fail "$scratch exists and was not made by this test"
  rm -rf -- "$scratch"
fi
mkdir -p -- "$scratch"
scratch=$(cd "$scratch" && pwd)
touch "$scratch/$marker"
cleanup() {
  if [[ ${MAIC_KEEP_SCRATCH:-0} == 1 ]]; then
    echo "scratch kept: $scratch"
  else
    rm -rf -- "$scratch"
  fi
}
trap cleanup EXIT

# Only the paths given here: nothing from the caller's environment.
unset MAIC_PLUGIN_PATH CMAKE_PREFIX_PATH
cd "$scratch"

prefix=$scratch/prefix
tpl=$scratch/tpl-build

cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt" | head -n 1; }

# ---- install ---------------------------------------------------------------------------------
step "cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$scratch/install.log" 2>&1 ||
  { cat "$scratch/install.log"; fail "cmake --install failed"; }
for f in bin/maic lib/libmaic_core.so include/maic/plugin.hpp include/maic/version.hpp \
  lib/cmake/maic/maicConfig.cmake lib/cmake/maic/maicConfigVersion.cmake \
  lib/cmake/maic/maicTargets.cmake lib/cmake/maic/MaicPlugin.cmake; do
  [[ -e $prefix/$f ]] || fail "not installed: $prefix/$f"
done
"$prefix/bin/maic" --version || fail "the installed maic does not start"

# ---- the template, out of tree -----------------------------------------------------------------
step "configure and build plugins/template against $prefix"
gen=$(cache_value CMAKE_GENERATOR)
args=(-S "$src/plugins/template" -B "$tpl" -DCMAKE_PREFIX_PATH="$prefix"
  -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
[[ -n $gen ]] && args+=(-G "$gen")
# The compiler and make program the core was built with (the plugin ABI is the C++ ABI).
for v in CMAKE_CXX_COMPILER CMAKE_MAKE_PROGRAM; do
  value=$(cache_value $v)
  [[ -n $value ]] && args+=("-D$v=$value")
done
"$cmake" "${args[@]}" >"$scratch/configure.log" 2>&1 ||
  { cat "$scratch/configure.log"; fail "configuring the template failed"; }
found=$(sed -n 's/^maic_DIR:[A-Z]*=//p' "$tpl/CMakeCache.txt")
[[ $found == "$prefix/lib/cmake/maic" ]] || fail "find_package(maic) found '$found', not $prefix"
"$cmake" --build "$tpl" >"$scratch/build.log" 2>&1 ||
  { cat "$scratch/build.log"; fail "building the template failed"; }
[[ -f $tpl/hello.so ]] || fail "no $tpl/hello.so (maic_add_plugin should build into the build dir)"

step "maic plugins --plugin-path $tpl"
list=$("$prefix/bin/maic" plugins --plugin-path "$tpl" 2>&1) || { echo "$list"; fail "maic plugins"; }
echo "$list"
grep -q '^hello\.scale_table ' <<<"$list" || fail "hello.scale_table is not listed"
grep -q '^hello\.constant ' <<<"$list" || fail "hello.constant is not listed"

# ---- example.yaml, with this test's parameters -------------------------------------------------
step "maic run example.yaml"
value_mm=3 rows=5 factor=-1.5 offset_mm=20
mkdir -p run
sed -e "s|^plugin_path:.*|plugin_path: [$tpl]|" \
  -e "s|^\( *value:\).*|\1 $value_mm mm|" -e "s|^\( *rows:\).*|\1 $rows|" \
  -e "s|^\( *factor:\).*|\1 $factor|" -e "s|^\( *offset:\).*|\1 $offset_mm mm|" \
  "$src/plugins/template/example.yaml" >run/example.yaml
for line in "plugin_path: \\[$tpl\\]" "value: $value_mm mm" "rows: $rows" "factor: $factor" \
  "offset: $offset_mm mm"; do
  grep -q "^ *$line\$" run/example.yaml || fail "example.yaml has no line '$line' to set"
done
status=0
"$prefix/bin/maic" run run/example.yaml -o run/out -j 1 --allow-workflow-plugins >run/log 2>&1 || status=$?
cat run/log
[[ $status -eq 0 ]] || fail "maic run exited with $status"
[[ -f run/out/results.h5 ]] || fail "no run/out/results.h5"

# One dataset as numbers, one per line.
dataset() {
  rm -f run/data.txt
  h5dump -y -w 0 -m '%.17g' -o run/data.txt -d "$1" run/out/results.h5 >/dev/null ||
    fail "h5dump cannot read $1"
  tr -d ' \n' <run/data.txt | tr ',' '\n'
  echo
}
# One dataset of names (no spaces or commas in them), one per line.
names() {
  dataset "$1" | tr -d '"'
}
# A scalar output's value: the `value` of its row of the index /outputs (results format 2; a
# scalar has no dataset of its own).
scalar_output() { # NODE PORT
  # one after the other: dataset() writes run/data.txt
  names /outputs/node >run/outputs-node.txt
  names /outputs/port >run/outputs-port.txt
  dataset /outputs/value >run/outputs-value.txt
  paste -d ' ' run/outputs-node.txt run/outputs-port.txt run/outputs-value.txt |
    awk -v n="$1" -v p="$2" '$1 == n && $2 == p { print $3; found = 1 } END { exit !found }' ||
    fail "no row $1.$2 in /outputs"
}
# Compares numbers (stdin) with the expected ones (args): same count, each within 1e-12 relative.
expect() {
  awk -v want="$*" 'NF {
      got[++n] = $1 + 0
    }
    END {
      m = split(want, w, " ")
      if (n != m) { printf "got %d values, expected %d\n", n, m; exit 1 }
      for (i = 1; i <= m; i++) {
        d = got[i] - w[i]; if (d < 0) d = -d
        s = w[i] < 0 ? -w[i] : w[i]
        if (d > 1e-12 * (s > 1e-300 ? s : 1)) { printf "value %d: got %.17g, expected %.17g\n", i, got[i], w[i]; exit 1 }
      }
      printf "ok: %d values\n", m
    }'
}
# x_k = (k+1) * value and y_k = factor * x_k + offset, in m (SI).
want_x=$(awk -v v="$value_mm" -v n="$rows" 'BEGIN { for (k = 1; k <= n; k++) printf "%.17g ", k * v * 1e-3 }')
want_y=$(awk -v v="$value_mm" -v n="$rows" -v f="$factor" -v o="$offset_mm" \
  'BEGIN { for (k = 1; k <= n; k++) printf "%.17g ", f * k * v * 1e-3 + o * 1e-3 }')
echo "expected y: $want_y"
dataset /nodes/scaled/out/x | expect "$want_x" || fail "/nodes/scaled/out/x"
dataset /nodes/scaled/out/y | expect "$want_y" || fail "/nodes/scaled/out/y"
scalar_output ramp value | expect "$(awk -v v="$value_mm" 'BEGIN { printf "%.17g", v * 1e-3 }')" ||
  fail "ramp.value in /outputs"

# ---- the installed plugin dir, found with no --plugin-path --------------------------------------
plugdir=$prefix/lib/maic/plugins
library_of() { # the library file `maic plugins show` reports for a component
  "$1/bin/maic" plugins show "$2" 2>&1 | sed -n 's/^ *library: [^ ]* (\([^,]*\),.*/\1/p'
}
if [[ -f $plugdir/io.so ]]; then
  step "installed io plugin, no --plugin-path"
  list=$("$prefix/bin/maic" plugins 2>&1) || { echo "$list"; fail "maic plugins (no --plugin-path)"; }
  echo "$list"
  io=$(grep -o '^io\.[A-Za-z0-9_]*' <<<"$list" | head -n 1) || true
  [[ -n $io ]] || fail "the installed maic does not list io.* from $plugdir"
  lib=$(library_of "$prefix" "$io")
  [[ $lib == "$plugdir/io.so" ]] || fail "$io comes from '$lib', not $plugdir/io.so"
else
  echo "SKIP: no $plugdir/io.so, io check skipped"
fi

# A module dropped into the installed plugin dir is found, even after the prefix moves.
step "relocated prefix"
mkdir -p "$plugdir"
cp "$tpl/hello.so" "$plugdir/"
moved=$scratch/moved-prefix
mv "$prefix" "$moved"
lib=$(library_of "$moved" hello.scale_table)
[[ $lib == "$moved/lib/maic/plugins/hello.so" ]] ||
  fail "after moving the prefix, hello.scale_table comes from '$lib'"
if [[ -f $moved/lib/maic/plugins/io.so ]]; then
  # grep reads to the end (not -q): an early exit would stop maic with SIGPIPE under pipefail
  "$moved/bin/maic" plugins 2>&1 | grep '^io\.' >/dev/null || fail "the moved maic does not list io.*"
fi

echo "PASS"
