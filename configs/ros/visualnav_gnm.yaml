# saferpath_ros as a drop-in for visualnav-transformer's ROS 1 deployment: GNM on a topological
# map with the SaferPath safety layer (../pipelines/gnm.yaml), on that deployment's topics, so
# the node replaces its navigate.py + pd_controller.py pair (docs/ros.md). NoMaD or ViNT:
# extend ../pipelines/nomad.yaml or ../pipelines/vint.yaml instead.
#   roslaunch saferpath_ros visualnav.launch topomap:=$PWD/topomaps/route
extends: ../pipelines/gnm.yaml
ros:
  image_topic: /usb_cam/image_raw        # topic_names.py IMAGE_TOPIC
  image_transport: raw
  odom_topic: /odom                      # topic_names.py ODOM_TOPIC
  cmd_vel_topic: /cmd_vel_mux/input/navi # robot.yaml vel_navi_topic (LoCoBot's velocity multiplexer)
  reached_goal_topic: /topoplan/reached_goal
  control_rate: 9                        # pd_controller.py RATE
  input_timeout: 1.0                     # pd_controller.py WAYPOINT_TIMEOUT
