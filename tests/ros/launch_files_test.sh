#!/usr/bin/env bash
# The shipped launch files resolve with roslaunch against the build's ROS package folder: each
# node's program exists, and the configuration files they name exist and validate.
# Usage: launch_files_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
export ROS_PACKAGE_PATH=$build/ros_package
export ROS_HOME=$(mktemp -d)
trap 'rm -rf "$ROS_HOME"' EXIT
cli=$build/bin/saferpath
experiment=$src/configs/experiments/smoke_corridor.yaml
for launch in visualnav official_saferpath sim_loop; do
  args=(saferpath_ros "$launch.launch")
  [ "$launch" = sim_loop ] && args+=("experiment:=$experiment")
  nodes=$(roslaunch --nodes "${args[@]}")
  for node in $nodes; do
    command=$(roslaunch --args "$node" "${args[@]}")
    program=$(printf '%s\n' "$command" | tr ' ' '\n' | grep '/saferpath[_a-z]*$' | head -1)
    [ -x "$program" ] || { echo "FAIL: $launch.launch: $node runs '$program', not an executable" >&2; exit 1; }
  done
  params=$(roslaunch --dump-params "${args[@]}")
  config=$(printf '%s\n' "$params" | sed -n 's|^/saferpath/config: ||p')
  if [ -n "$config" ]; then
    [ -f "$config" ] || { echo "FAIL: $launch.launch names the config $config, which does not exist" >&2; exit 1; }
    env -u SAFERPATH_PLUGIN_PATH "$cli" validate "$config" >/dev/null ||
      { echo "FAIL: $launch.launch: $config does not validate" >&2; exit 1; }
  fi
  echo "ok: $launch.launch ($(echo $nodes | wc -w) node(s)${config:+, $config})"
done
