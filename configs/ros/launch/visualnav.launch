<!-- saferpath_ros in place of visualnav-transformer's navigate.py + pd_controller.py (docs/ros.md).
     Start the robot (camera, base, velocity multiplexer) as for visualnav-transformer, e.g. its
     vint_locobot.launch, then:
       roslaunch saferpath_ros visualnav.launch topomap:=/abs/path/to/topomaps/route
     config: a pipeline file with a ros: section (configs/ros/visualnav_gnm.yaml by default). -->
<launch>
  <arg name="config" default="$(find saferpath_ros)/configs/ros/visualnav_gnm.yaml"/>
  <arg name="topomap" default=""/>
  <arg name="set" default="[]"/>
  <node name="saferpath" pkg="saferpath_ros" type="saferpath_ros" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="topomap" value="$(arg topomap)" if="$(eval topomap != '')"/>
    <rosparam param="set" subst_value="true">$(arg set)</rosparam>
  </node>
</launch>
