#pragma once
// Figures of an experiment's results (PNG, OpenCV).

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"

namespace cv {
class VideoWriter;
}

namespace saferpath::experiment {

// Top-down maps of one method's trials, small multiples: one panel per trial (the first
// kPathsFigurePanels trials), each over that trial's own world (prior layer dark, unseen layer
// light, randomised obstacles as drawn for it), with metre ticks on its edges, the path (green:
// success, red: failure), collision points (black crosses), start and goal (or the region) and
// an end marker by outcome (success disc, collision cross, stuck square, timeout triangle).
// Writes `path` (PNG). Throws std::runtime_error when the image cannot be written.
inline constexpr int kPathsFigurePanels = 24;
void write_paths_figure(const ExperimentSpec& spec, const std::string& method,
                        const std::vector<TrialRecord>& records, const std::string& path);

// Camera-frame figures of one (method, trial): every `spec.frames.every`-th frame drawn by
// draw_frame_overlay() into `folder`/frame_<sequence>.png (at most spec.frames.max_frames), the
// last kTailFrames frames of the trial too (finish() writes them: how a failure ended), and
// with spec.frames.video every frame into `folder`.avi (MJPG at the camera frame rate).
// Use observer() as the trial's FrameObserver, then call finish(). Throws std::runtime_error
// when a file cannot be written.
class FrameFigureWriter {
 public:
  static constexpr std::size_t kTailFrames = 6;
  FrameFigureWriter(const ExperimentSpec& spec, std::string folder);
  void operator()(const Observation& observation, const FrameReport& frame);
  // A FrameObserver that feeds this writer (which must outlive it).
  FrameObserver observer();
  // Writes the buffered last frames that the every / max_frames rule did not write.
  void finish();

 private:
  void write(const Observation& observation, const FrameReport& frame);
  const ExperimentSpec& spec_;
  std::string folder_;
  int written_ = 0;
  std::vector<std::pair<Observation, FrameReport>> tail_;  // the newest frames not yet written (drawn when written)
  std::shared_ptr<cv::VideoWriter> video_;
};

}  // namespace saferpath::experiment
