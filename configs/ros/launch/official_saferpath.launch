<!-- saferpath_ros on the official SaferPath node's topic names (/camera/color/image_raw, /odom,
     /score_map, /topoplan/reached_goal; Twist on /cmd_vel). docs/ros.md.
       roslaunch saferpath_ros official_saferpath.launch topomap:=/abs/path/to/topomaps/route -->
<launch>
  <arg name="config" default="$(find saferpath_ros)/configs/ros/official_saferpath.yaml"/>
  <arg name="topomap" default=""/>
  <arg name="set" default="[]"/>
  <node name="saferpath" pkg="saferpath_ros" type="saferpath_ros" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="topomap" value="$(arg topomap)" if="$(eval topomap != '')"/>
    <rosparam param="set" subst_value="true">$(arg set)</rosparam>
  </node>
</launch>
