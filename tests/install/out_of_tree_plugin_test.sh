#!/usr/bin/env bash
# Installs SaferPath into a temporary prefix, builds examples/custom_refiner against it with
# find_package(saferpath), and checks that the installed CLI finds the plugin through
# SAFERPATH_PLUGIN_PATH and runs a pipeline that uses it.
# Usage: out_of_tree_plugin_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$src/examples/custom_refiner" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/example" >/dev/null

plugin_dir=$work/example/plugins
export SAFERPATH_PLUGIN_PATH=$plugin_dir
list=$("$prefix/bin/saferpath" plugins list)
echo "$list"
grep -q "lateral_shift" <<<"$list" || { echo "FAIL: lateral_shift not listed"; exit 1; }
grep -q "$prefix/lib/saferpath/plugins/saferpath_tracker_pd.so" <<<"$list" \
  || { echo "FAIL: installed built-in plugins not found beside the installed core"; exit 1; }

"$prefix/bin/saferpath" plugins describe lateral_shift

run=$("$prefix/bin/saferpath" dry-run "$src/examples/custom_refiner/pipeline.yaml" --frames 4)
echo "$run"
grep -q "refiner=lateral_shift" <<<"$run" || { echo "FAIL: pipeline did not use the plugin"; exit 1; }
grep -q "0 frame(s) with a failed stage" <<<"$run" || { echo "FAIL: a stage failed"; exit 1; }
grep -q "refinement=feasible" <<<"$run" || { echo "FAIL: the example refiner found no safe shift"; exit 1; }
echo "out-of-tree plugin: OK"
