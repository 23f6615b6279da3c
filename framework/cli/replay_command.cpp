// saferpath replay PIPELINE.yaml --images DIR | --bag FILE --image-topic T: runs a pipeline over
// recorded camera frames and writes what it saw and decided as overlay images (and optionally a
// video) — how a robot's recording is checked offline. See docs/cli.md and docs/ros.md.
//
// Robot states: with --odom, row k of the CSV is the state at frame k (its time is the capture
// time); with --odom-topic, the bag's odometry interpolated at each frame's stamp. Without
// either, frame k is taken at k / --frame-rate and the pose is dead-reckoned from the
// pipeline's own commands (a unicycle at --control-rate, as dry-run does), so the tracker sees
// the velocities it commanded.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "replay_sources.h"
#include "saferpath/frame_overlay.h"
#include "saferpath/pipeline.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/unicycle.h"

namespace saferpath::cli {
namespace fs = std::filesystem;

namespace {

// The frame as the pipeline wants it: RGB at the camera's resolution.
cv::Mat at_camera_resolution(cv::Mat rgb, const CameraModel& camera, Logger& logger, bool& warned) {
  const cv::Size size(camera.width(), camera.height());
  if (rgb.size() != size) {
    if (!warned)
      logger.warn("frames are ", rgb.cols, "x", rgb.rows, ", the camera ", size.width, "x", size.height,
                  ": resizing every frame to the camera's resolution (its intrinsics are for that size)");
    warned = true;
    cv::resize(rgb, rgb, size, 0, 0, rgb.cols > size.width ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  return rgb;
}

// What replay shows for a frame it could not plan: a grey image saying so.
cv::Mat unreadable_overlay(const CameraModel& camera, const ReplayFrame& frame) {
  cv::Mat image(std::max(camera.height(), 120), std::max(camera.width(), 320), CV_8UC3, cv::Scalar(90, 90, 90));
  cv::putText(image, frame.error_title + ": stop", {8, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1);
  cv::putText(image, frame.name, {8, 50}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
  return image;
}

}  // namespace

int replay(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("replay takes one PIPELINE file");
  if (args.has("--images") == args.has("--bag"))
    throw UsageError("replay needs --images DIR (the recorded frames) or --bag FILE --image-topic TOPIC, not both");
  if (args.has("--images") && (args.has("--image-topic") || args.has("--odom-topic")))
    throw UsageError("--image-topic and --odom-topic go with --bag; a folder takes --odom CSV");
  if (args.has("--bag") && args.has("--odom")) throw UsageError("--odom CSV goes with --images; a bag takes --odom-topic");
  const std::unique_ptr<ReplaySource> source = args.has("--bag") ? bag_source(args) : folder_source(args);
  const bool strict = args.has("--strict");
  const bool odometry = source->has_odometry();
  const LoopRates rates = loop_rates(args);
  const double frame_rate = rates.frame_rate, control_rate = rates.control_rate;

  PluginRegistry registry(Logger(LogLevel::kWarn));
  const PipelineDocument doc = load_pipeline_document(args.positional[0], args.values("--set"), registry);
  Logger logger(doc.log_level);
  Logger log = logger.child("replay");
  Pipeline pipeline(doc.parameters.get_section("pipeline"), doc.robot, registry, logger, doc.seed);
  const RobotDescription& robot = pipeline.robot();
  const fs::path out = args.value("--out", (fs::path("results") / "replay" / fs::path(args.positional[0]).stem()).string());
  fs::create_directories(out);
  std::ofstream csv(out / "frames.csv");
  csv << "frame,image,time,x,y,yaw,guidance,samples,chosen_sample,goal_reached,refinement,decision,v,omega,"
         "guidance_ms,mapper_ms,refiner_ms,supervisor_ms,reason\n";
  std::unique_ptr<cv::VideoWriter> video;
  const auto& names = pipeline.plugin_names();
  std::printf("replay: %zu frames from %s; pipeline guidance=%s mapper=%s refiner=%s supervisor=%s tracker=%s; "
              "states from %s\n",
              source->size(), source->description().c_str(), names[0].c_str(), names[1].c_str(), names[2].c_str(),
              names[3].c_str(), names[4].c_str(),
              !odometry ? "the pipeline's own commands" : args.has("--bag") ? "--odom-topic" : "--odom");

  RobotState state;
  const long ticks_per_frame = std::max(1L, static_cast<long>(std::lround(control_rate / frame_rate)));
  const double control_dt = 1.0 / (frame_rate * static_cast<double>(ticks_per_frame));
  bool warned = false;
  int failures = 0, unreadable = 0;
  const std::vector<std::string> skipped = source->skipped();
  for (const std::string& s : skipped) {
    if (strict) throw std::runtime_error("--strict: " + s);
    log.warn("skipped ", s);
  }
  cv::Size video_size;
  ReplayFrame frame;
  for (std::size_t k = 0; source->next(frame); ++k) {
    if (frame.has_state) state = frame.state;
    Observation obs;
    obs.sequence = k;
    obs.time = odometry ? state.time : static_cast<double>(k) / frame_rate;
    state.time = obs.time;
    if (!frame.error.empty()) {
      if (strict) throw std::runtime_error("--strict: " + frame.error);
      // A safe stop for this frame: no command but zero, the reason in the log and frames.csv.
      ++unreadable;
      log.warn("frame ", k, ": ", frame.error, "; stopping for this frame (--strict makes this an error)");
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05zu.png", k);
      cv::Mat overlay = unreadable_overlay(robot.camera, frame);
      if (video_size.area() > 0) cv::resize(overlay, overlay, video_size);
      if (!cv::imwrite((out / name).string(), overlay)) throw std::runtime_error("cannot write " + (out / name).string());
      if (video) video->write(overlay);
      std::string reason = frame.error;
      std::replace(reason.begin(), reason.end(), '"', '\'');
      csv << k << "," << frame.name << "," << obs.time << "," << state.pose.x << "," << state.pose.y << ","
          << state.pose.theta << ",unreadable,0,0,0,-,stop,0,0,0,0,0,0,\"" << reason << "\"\n";
      std::printf("frame %zu %s t=%.2fs %s: decision=stop cmd=(0.000 m/s, 0.000 rad/s)\n", k, frame.name.c_str(),
                  obs.time, frame.error_title.c_str());
      if (!odometry) state.v = state.omega = 0.0;  // stopped: the pose stays
      continue;
    }
    obs.rgb = at_camera_resolution(frame.rgb, robot.camera, log, warned);
    obs.state = state;
    const FrameReport& f = pipeline.on_frame(obs);
    failures += f.stage_failed ? 1 : 0;
    const ControlReport c = pipeline.on_control(state);
    if (!odometry) {
      RobotState s = step_unicycle(state, c.command, robot, control_dt);
      for (long t = 1; t < ticks_per_frame; ++t) s = step_unicycle(s, pipeline.on_control(s).command, robot, control_dt);
      state = s;
    }

    const cv::Mat overlay = draw_frame_overlay(obs.rgb, robot.camera, robot, f);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05zu.png", k);
    if (!cv::imwrite((out / name).string(), overlay)) throw std::runtime_error("cannot write " + (out / name).string());
    if (args.has("--video")) {
      if (!video) {
        const std::string path = (out / "replay.avi").string();
        video = std::make_unique<cv::VideoWriter>(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frame_rate,
                                                  overlay.size());
        if (!video->isOpened()) throw std::runtime_error("cannot open the video " + path + " (MJPG)");
        video_size = overlay.size();
      }
      video->write(overlay);
    }
    const std::string refinement = f.refinement.status.empty() ? "-" : (f.refinement.feasible ? "feasible" : "infeasible");
    std::string reason = f.decision.reason;
    std::replace(reason.begin(), reason.end(), '"', '\'');
    csv << k << "," << frame.name << "," << obs.time << "," << obs.state.pose.x << ","
        << obs.state.pose.y << "," << obs.state.pose.theta << "," << to_string(f.guidance.status) << ","
        << f.guidance.samples.size() << "," << f.guidance.chosen_sample << "," << (f.guidance.goal_reached ? 1 : 0)
        << "," << refinement << "," << to_string(f.decision.action) << "," << c.command.v << "," << c.command.omega;
    for (std::size_t s = 0; s < 4; ++s) csv << "," << 1e3 * f.seconds[s];
    csv << ",\"" << reason << "\"\n";
    std::printf("frame %zu %s t=%.2fs guidance=%s/%zu poses refinement=%s decision=%s cmd=(%.3f m/s, %.3f rad/s) [%s]\n",
                k, frame.name.c_str(), obs.time, to_string(f.guidance.status),
                f.guidance.trajectory.size(), refinement.c_str(), to_string(f.decision.action), c.command.v,
                c.command.omega, f.decision.reason.c_str());
  }
  const StageTimings t = pipeline.timings();
  std::printf("stage wall time (median / p99, ms):");
  for (std::size_t s = 0; s < kPipelineStageCount; ++s) {
    const auto stage = static_cast<PipelineStage>(s);
    std::printf(" %s %.3f/%.3f", to_string(stage), 1e3 * t.quantile(stage, 0.5), 1e3 * t.quantile(stage, 0.99));
  }
  std::printf("\n%d frame(s) with a failed stage, %d unreadable frame(s) (stopped), %zu skipped entr%s; wrote %s "
              "(frame_*.png, frames.csv%s)\n",
              failures, unreadable, skipped.size(), skipped.size() == 1 ? "y" : "ies",
              out.string().c_str(), video ? ", replay.avi" : "");
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
