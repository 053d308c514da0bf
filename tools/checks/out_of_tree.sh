#!/usr/bin/env bash
# The out-of-tree flow of docs/extending.md, as a user of an installed blocksim goes
# through it (the OutOfTreeExample test):
#   1. install the build into a temporary prefix;
#   2. configure examples/out_of_tree against that prefix only (not the build tree),
#      build it, run its tests (the Backlash unit test, the embedding program);
#   3. run its diagram, which loads the block library with <plugin>, through the
#      installed `blocksim`;
#   4. `blocksim new-block`, then configure, build and test the skeleton as written;
#   5. when the build has the Python module, import it from the prefix's site-packages
#      (linking the prefix's libraries) and run a diagram.
#
#   tools/checks/out_of_tree.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/blocksim_out_of_tree_XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

step() { echo "out_of_tree: $*"; }

step "install into $prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
blocksim=$prefix/bin/blocksim
# The installed command must use the installed libraries, not the build tree's.
if ldd "$blocksim" | grep libblocksim_ | grep -v "$prefix/" ; then
  echo "out_of_tree: $blocksim links libraries outside the prefix" >&2; exit 1
fi

# Every library they need resolves, the back-end modules' too (HDF5, Ceres, Open MPI,
# ..., which the package's users do not find_package: framework/module.h).
for module in hdf5 mat graphviz ceres serve; do
  [ -f "$prefix/lib/blocksim/blocksim_$module.so" ] || { echo "out_of_tree: the $module module is not installed" >&2; exit 1; }
done
if ldd "$blocksim" "$prefix"/lib/libblocksim_cluster.so "$prefix"/lib/blocksim/*.so | grep "not found"; then
  echo "out_of_tree: a library of the installed blocksim is not found" >&2; exit 1
fi

for f in share/blocksim/diagrams/closed_loop_cascade.xml share/blocksim/diagrams/lib/pneumatic_actuator.xml \
         include/blocksim/framework/embed/blocksim.h include/blocksim/framework/testing/block_harness.h \
         include/blocksim/framework/version.h lib/cmake/blocksim/blocksimConfigVersion.cmake; do
  [ -f "$prefix/$f" ] || { echo "out_of_tree: $f is not installed" >&2; exit 1; }
done

# Only the prefix: no package registry, so the build tree cannot be found by accident.
configure() {
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >/dev/null
  local found
  found=$(grep '^blocksim_DIR:' "$2/CMakeCache.txt" | cut -d= -f2)
  [ "$found" = "$prefix/lib/cmake/blocksim" ] || { echo "out_of_tree: found blocksim at '$found'" >&2; exit 1; }
}

step "build examples/out_of_tree against the prefix"
configure "$src/examples/out_of_tree" "$work/backlash"
cmake --build "$work/backlash" >/dev/null
ctest --test-dir "$work/backlash" --output-on-failure | tail -n 3

step "run its diagram through the installed blocksim"
"$blocksim" run "$work/backlash/backlash_demo.xml" --out "$work/backlash.csv" --quiet
head -n 1 "$work/backlash.csv" | grep -qx 'time,u,y'
"$blocksim" blocks --plugin "$work/backlash/libbacklash_blocks.so" | grep -F "ExampleBacklash  [mechanics, from $work/backlash/libbacklash_blocks.so]"

# The installed cluster layer: a sweep on 2 ranks writes the CSV of one process.
if command -v mpirun >/dev/null; then
  step "sweep on 2 ranks through the installed blocksim"
  asroot=(); [ "$(id -u)" -eq 0 ] && asroot=(--allow-run-as-root)
  sweep=(sweep "$prefix/share/blocksim/diagrams/closed_loop_pid.xml" --grid "Kp=100,150,200" --quiet)
  "$blocksim" "${sweep[@]}" --jobs 1 --out "$work/sweep1.csv"
  mpirun -n 2 --oversubscribe "${asroot[@]}" "$blocksim" "${sweep[@]}" --jobs 1 --out "$work/sweep2.csv"
  cmp "$work/sweep1.csv" "$work/sweep2.csv"
fi

step "the installed back-end modules: HDF5, MAT and SVG through the installed blocksim"
lag=$prefix/share/blocksim/diagrams/examples/first_order_lag.xml
(unset BLOCKSIM_MODULE_DIR
 "$blocksim" run "$lag" --out "$work/lag.h5" --quiet
 "$blocksim" run "$lag" --out "$work/lag.mat" --quiet
 "$blocksim" draw "$lag" -o "$work/lag.svg")
head -c 8 "$work/lag.h5" | grep -q HDF
grep -q '<svg' "$work/lag.svg"

step "new-block skeleton: generate, build, test"
"$blocksim" new-block FirstOrderLag --dir "$work/skeleton" >/dev/null
configure "$work/skeleton" "$work/skeleton/build"
cmake --build "$work/skeleton/build" >/dev/null
ctest --test-dir "$work/skeleton/build" --output-on-failure | tail -n 3
if [ -d "$build/python/blocksim" ]; then
  step "the Python module from the prefix's site-packages"
  init=$(find "$prefix/lib" -path '*-packages/blocksim/__init__.py' | head -n 1)
  [ -n "$init" ] || { echo "out_of_tree: the Python package is not installed" >&2; exit 1; }
  core=$(find "$(dirname "$init")" -name '_core*.so')
  if ldd "$core" | grep libblocksim_ | grep -v "$prefix/" ; then
    echo "out_of_tree: $core links libraries outside the prefix" >&2; exit 1
  fi
  (cd "$work" && PYTHONPATH=$(dirname "$(dirname "$init")") /usr/bin/python3 -c "
import blocksim, sys
assert blocksim.__file__.startswith('$prefix/'), blocksim.__file__
r = blocksim.load('$prefix/share/blocksim/diagrams/closed_loop_cascade.xml').run(t_end=0.5)
assert r['x'][0] == 0.25 and r.time[-1] == 0.5
print('out_of_tree: python', blocksim.__version__, len(r), 'rows')")
fi
step "ok"
