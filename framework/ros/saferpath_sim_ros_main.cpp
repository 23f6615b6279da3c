// saferpath_sim_ros: the simulator as a ROS robot (docs/ros.md, "The simulator over ROS").
//   saferpath_sim_ros _experiment:=configs/experiments/smoke_corridor.yaml [_trial:=0] [_real_time_factor:=2]
//                     [_publish_clock:=true] [_set:="[k=v, ...]"]
// Exit status: 0 when the trial succeeded, 3 when it ended otherwise (collision, stuck,
// timeout) or was interrupted, 2 for a configuration error, 1 for any other failure.
#include <csignal>
#include <iostream>

#include <ros/ros.h>

#include "saferpath/config_error.h"
#include "saferpath/ros/ros_parameters.h"
#include "saferpath/ros/sim_ros_robot.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "saferpath_sim", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  ros::NodeHandle nh, private_nh("~");
  std::unique_ptr<saferpath::ros1::SimRosRobot> sim;
  try {
    const saferpath::ParameterSchema& schema = saferpath::ros1::sim_ros_parameters().schema();
    saferpath::ros1::refuse_unknown_ros_parameters(private_nh, {&schema}, {"set"});
    const saferpath::ros1::SimRosSettings settings = saferpath::ros1::sim_ros_parameters().read(
        saferpath::ros1::ros_parameters_section(private_nh, schema, "sim"));
    sim = std::make_unique<saferpath::ros1::SimRosRobot>(settings, saferpath::ros1::ros_overrides(private_nh), nh,
                                                         private_nh);
  } catch (const saferpath::ConfigError& e) {
    std::cerr << "saferpath_sim_ros: configuration error:\n" << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "saferpath_sim_ros: " << e.what() << "\n";
    return 1;
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const saferpath::ros1::SimRosOutcome outcome = sim->run([] { return !g_stop && ros::ok(); });
  ros::WallDuration(0.3).sleep();  // let the latched outcome reach its subscribers
  spinner.stop();
  sim.reset();
  ros::shutdown();
  return outcome.outcome == "success" && !g_stop ? 0 : 3;
}
