#pragma once
// The inputs of `saferpath replay`: a folder of recorded frames and an optional odometry CSV.

#include <string>
#include <vector>

#include "saferpath/command.h"

namespace saferpath::cli {

// The frames of a replay folder, and the entries named like images that are not image files.
struct FrameList {
  std::vector<std::string> frames;  // paths, in natural order
  std::vector<std::string> skipped;  // "PATH: why" (a folder, a dangling symbolic link, ...)
};

// The image files (.png, .jpg, .jpeg, .bmp, any case) directly in `folder`, in natural order:
// names compare piece by piece, runs of digits by their value (frame_2 before frame_10).
// Regular files and symbolic links to them count; other entries with such names are listed in
// `skipped`. Throws UsageError when the folder does not exist or holds no image.
FrameList list_frames(const std::string& folder);

// Odometry at capture, one row per frame in the frames' order: `time,x,y,yaw[,v,omega]`
// (seconds, metres, radians in the odom frame; m/s and rad/s, 0 when absent). Blank lines and
// lines starting with '#' are skipped; a first line that is not numeric is a header. Throws
// std::runtime_error "FILE:LINE: ..." on a malformed row, a non-finite value or a time that
// does not increase.
std::vector<RobotState> read_odometry_csv(const std::string& path);

}  // namespace saferpath::cli
