#include "saferpath/ros_node_settings.h"

namespace saferpath {

const BoundParameters<RosNodeSettings>& ros_node_parameters() {
  static const BoundParameters<RosNodeSettings> bound = [] {
    using S = RosNodeSettings;
    BoundParameters<S> b;
    // Defaults: visualnav-transformer's ROS 1 deployment (deployment/src/topic_names.py and
    // config/robot.yaml), so the node replaces its navigate.py + pd_controller.py pair.
    b.bind("image_topic", &S::image_topic, "/usb_cam/image_raw",
           "Camera topic (sensor_msgs/Image; with image_transport compressed, sensor_msgs/CompressedImage on "
           "IMAGE_TOPIC/compressed)");
    b.bind_enum("image_transport", &S::image_transport, "raw",
                {{"raw", ImageTransport::kRaw}, {"compressed", ImageTransport::kCompressed}},
                "How the camera is sent: raw Image or CompressedImage (JPEG/PNG)");
    b.bind("odom_topic", &S::odom_topic, "/odom", "Odometry topic (nav_msgs/Odometry): the pose and velocity");
    b.bind("depth_topic", &S::depth_topic, "",
           "Metric depth image aligned with the camera (32FC1 metres or 16UC1 millimetres); empty: none (monocular)");
    b.bind("depth_sync_tolerance", &S::depth_sync_tolerance, 0.05,
           "A depth image pairs with the camera frame whose stamp is this close; a frame without one is planned "
           "without depth")
        .unit("s")
        .at_least(0);
    b.bind("cmd_vel_topic", &S::cmd_vel_topic, "/cmd_vel_mux/input/navi", "Velocity command topic (geometry_msgs/Twist)");
    b.bind("reached_goal_topic", &S::reached_goal_topic, "/topoplan/reached_goal",
           "std_msgs/Bool each planned frame: whether the guidance reports the goal reached; empty: not published");
    b.bind("score_map_topic", &S::score_map_topic, "",
           "nav_msgs/OccupancyGrid of the score field ahead of the robot (0 free, 50 boundary, 100 obstacle, -1 "
           "unobserved); empty: not published");
    b.bind("score_map_cells", &S::score_map_cells, 96, "Cells along each side of the published score map").range(8, 1024);
    b.bind("score_map_resolution", &S::score_map_resolution, 0.1, "Cell size of the published score map")
        .unit("m")
        .greater_than(0);
    b.bind("control_rate", &S::control_rate, 10.0, "Rate of velocity commands (the tracker runs at each tick)")
        .unit("Hz")
        .greater_than(0)
        .at_most(1000);
    b.bind("max_plan_rate", &S::max_plan_rate, 0.0,
           "Most frames planned per second; 0: every frame that arrives while the planner is free (frames that "
           "arrive while it is busy are dropped but the newest)")
        .unit("Hz")
        .at_least(0);
    b.bind("input_timeout", &S::input_timeout, 1.0,
           "No camera frame or no odometry for longer than this: zero velocity until both are fresh again")
        .unit("s")
        .greater_than(0);
    b.bind("odom_frame", &S::odom_frame, "",
           "frame_id of the published paths and score map; empty: the odometry's header.frame_id (odom when that "
           "is empty too)");
    b.bind("publish_overlay", &S::publish_overlay, true,
           "Publish the camera image with the score field and trajectories drawn on it (~overlay) while someone "
           "subscribes");
    return b;
  }();
  return bound;
}

}  // namespace saferpath
