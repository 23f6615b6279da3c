// saferpath dry-run FILE: runs a pipeline over synthetic observations with a kinematic robot.
//
// No scene is rendered: frames are a plain floor-coloured image and no depth, so perception
// plugins see an empty world. It shows that the stages load, run, and what they decide, and
// reports the stage timings; closed-loop evaluation in scenes is `saferpath run`.
#include <cstdio>
#include <iostream>

#include <opencv2/core.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/pipeline.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/unicycle.h"

namespace saferpath::cli {

int dry_run(const Arguments& args) {
  if (args.positional.size() != 1) throw UsageError("dry-run takes one pipeline FILE");
  const long frames = args.integer("--frames", 5, 1, 1000000);
  const LoopRates rates = loop_rates(args);
  const double frame_rate = rates.frame_rate, control_rate = rates.control_rate;

  PluginRegistry registry(Logger(LogLevel::kWarn));
  const PipelineDocument doc = load_pipeline_document(args.positional[0], args.values("--set"), registry);
  Logger logger(doc.log_level);
  Pipeline pipeline(doc.parameters.get_section("pipeline"), doc.robot, registry, logger, doc.seed);
  const RobotDescription& robot = pipeline.robot();
  const auto& names = pipeline.plugin_names();
  std::printf("pipeline: guidance=%s mapper=%s refiner=%s supervisor=%s tracker=%s; robot %s; %ld frames at %.3g Hz, control at %.3g Hz\n",
              names[0].c_str(), names[1].c_str(), names[2].c_str(), names[3].c_str(), names[4].c_str(),
              robot.name.c_str(), frames, frame_rate, control_rate);

  const cv::Mat floor(robot.camera.height(), robot.camera.width(), CV_8UC3, cv::Scalar(128, 118, 105));
  RobotState state;
  const long ticks_per_frame = std::max(1L, static_cast<long>(std::lround(control_rate / frame_rate)));
  const double control_dt = 1.0 / (frame_rate * static_cast<double>(ticks_per_frame));
  int failures = 0;
  for (long k = 0; k < frames; ++k) {
    Observation obs;
    obs.sequence = static_cast<std::uint64_t>(k);
    obs.time = state.time;
    obs.rgb = floor;
    obs.state = state;
    const FrameReport& f = pipeline.on_frame(obs);
    failures += f.stage_failed ? 1 : 0;
    Command first;
    for (long t = 0; t < ticks_per_frame; ++t) {
      const ControlReport c = pipeline.on_control(state);
      if (t == 0) first = c.command;
      state = step_unicycle(state, c.command, robot, control_dt);
    }
    std::printf("frame %ld t=%.2fs pose=(%.3f, %.3f, %.3f) guidance=%s/%zu poses refinement=%s decision=%s cmd=(%.3f m/s, %.3f rad/s) [%s]\n",
                k, obs.time, obs.state.pose.x, obs.state.pose.y, obs.state.pose.theta,
                to_string(f.guidance.status), f.guidance.trajectory.size(),
                f.refinement.status.empty() ? "-" : (f.refinement.feasible ? "feasible" : "infeasible"),
                to_string(f.decision.action), first.v, first.omega, f.decision.reason.c_str());
  }
  const StageTimings t = pipeline.timings();
  std::printf("stage wall time (median / p99, ms):");
  for (std::size_t s = 0; s < kPipelineStageCount; ++s) {
    const auto stage = static_cast<PipelineStage>(s);
    std::printf(" %s %.3f/%.3f", to_string(stage), 1e3 * t.quantile(stage, 0.5), 1e3 * t.quantile(stage, 0.99));
  }
  std::printf("\nfinal pose (%.3f, %.3f, %.3f) after %.2f s; %d frame(s) with a failed stage\n", state.pose.x,
              state.pose.y, state.pose.theta, state.time, failures);
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
