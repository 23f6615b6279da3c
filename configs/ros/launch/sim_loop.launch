<!-- The whole loop over ROS: the simulator as a ROS robot (saferpath_sim_ros) and saferpath_ros
     running one method of an experiment on the same trial, on simulated time (docs/ros.md).
       roslaunch saferpath_ros sim_loop.launch experiment:=/abs/path/configs/experiments/smoke_corridor.yaml
     The simulator node ends the launch when the trial ends (its ~outcome says how). -->
<launch>
  <arg name="experiment"/>
  <arg name="method" default="saferpath"/>
  <arg name="trial" default="0"/>
  <arg name="real_time_factor" default="1.0"/>
  <param name="/use_sim_time" value="true"/>
  <node name="saferpath_sim" pkg="saferpath_ros" type="saferpath_sim_ros" output="screen" required="true">
    <param name="experiment" value="$(arg experiment)"/>
    <param name="trial" value="$(arg trial)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="publish_clock" value="true"/>
  </node>
  <node name="saferpath" pkg="saferpath_ros" type="saferpath_ros" output="screen">
    <param name="experiment" value="$(arg experiment)"/>
    <param name="method" value="$(arg method)"/>
    <param name="trial" value="$(arg trial)"/>
    <param name="depth_topic" value="/camera/depth/image_raw"/>
  </node>
</launch>
