# saferpath_ros on the official SaferPath node's topics (its ROS 2 navigation and controller
# nodes; docs/ros.md, "Topics of the official node"): NoMaD with the SaferPath safety layer
# (../pipelines/nomad.yaml). The official controller sends a Unitree Go2 sport request on
# /api/sport/request; this node sends a geometry_msgs/Twist on /cmd_vel, the official code's
# own (commented-out) alternative.
#   roslaunch saferpath_ros official_saferpath.launch topomap:=$PWD/topomaps/route
extends: ../pipelines/nomad.yaml
ros:
  image_topic: /camera/color/image_raw
  image_transport: raw
  odom_topic: /odom
  cmd_vel_topic: /cmd_vel
  reached_goal_topic: /topoplan/reached_goal
  score_map_topic: /score_map   # 96 x 96 cells of 0.1 m, as the official map (here the signed score, in the odom frame)
  score_map_cells: 96
  score_map_resolution: 0.1
  control_rate: 10
