#!/usr/bin/env bash
# Installs SaferPath into a temporary prefix, builds examples/custom_refiner against it with
# find_package(saferpath), and checks that the installed CLI finds the plugin through
# SAFERPATH_PLUGIN_PATH and runs a pipeline that uses it; then builds and runs
# examples/host_program, which creates plugins by name from its own code.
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

# A config outside every SaferPath folder names the installed configs portably.
cat >"$work/outside.yaml" <<'YAML'
robot: {extends: "@saferpath/robots/turtlebot3.yaml"}
pipeline:
  guidance: {plugin: fixed, waypoints: [[0.5, 0.0], [1.0, 0.0]]}
  mapper: none
  refiner: passthrough
  supervisor: passthrough
  tracker: pd
YAML
"$prefix/bin/saferpath" validate "$work/outside.yaml" | grep -q "valid; robot turtlebot3" \
  || { echo "FAIL: @saferpath/ did not reach the installed configs"; exit 1; }
test -f "$prefix/share/saferpath/configs/robots/turtlebot3.yaml" || { echo "FAIL: configs not installed"; exit 1; }
echo "installed configs by @saferpath/: OK"

# A host program that creates tsm, mp_sves and mpc by name (docs/embedding.md).
cmake -S "$src/examples/host_program" -B "$work/host" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/host" >/dev/null
unset SAFERPATH_PLUGIN_PATH
host=$("$work/host/host_program" "$src/configs/robots/turtlebot3.yaml")
echo "$host"
grep -q "^refinement: " <<<"$host" || { echo "FAIL: no refinement"; exit 1; }
grep -q "^command: v = " <<<"$host" || { echo "FAIL: no command"; exit 1; }
grep -q "refused as expected: host_program:1:11: error: refiner.samples = '1': out of range" <<<"$host" \
  || { echo "FAIL: the bad parameter was not refused with its rule"; exit 1; }
echo "host program: OK"
