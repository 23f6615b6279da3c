#pragma once
// Figures of an experiment's results (PNG, OpenCV).

#include <memory>
#include <string>
#include <vector>


#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"

namespace cv {
class VideoWriter;
}

namespace saferpath::experiment {

// Top-down map of one method's trials: the obstacles of trial 0's world (prior layer dark,
// unseen layer light; other trials' random obstacles differ), every trial's path (green:
// success, red: failure), collision points (black crosses), start and goal (or the region).
// Writes `path` (PNG). Throws std::runtime_error when the image cannot be written.
void write_paths_figure(const ExperimentSpec& spec, const std::string& method,
                        const std::vector<TrialRecord>& records, const std::string& path);

// Camera-frame figures of one (method, trial): every `spec.frames.every`-th frame drawn by
// draw_frame_overlay() into `folder`/frame_<sequence>.png (at most spec.frames.max_frames), and
// with spec.frames.video every frame into `folder`.avi (MJPG at the camera frame rate).
// Use it as the trial's FrameObserver. Throws std::runtime_error when a file cannot be written.
class FrameFigureWriter {
 public:
  FrameFigureWriter(const ExperimentSpec& spec, std::string folder);
  void operator()(const Observation& observation, const FrameReport& frame);

 private:
  const ExperimentSpec& spec_;
  std::string folder_;
  int written_ = 0;
  std::shared_ptr<cv::VideoWriter> video_;  // shared: std::function needs a copyable observer
};

}  // namespace saferpath::experiment
