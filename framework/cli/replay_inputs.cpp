#include "replay_inputs.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "arguments.h"

namespace saferpath::cli {
namespace fs = std::filesystem;
namespace {

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp";
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Natural order: runs of digits compare by their value, everything else by character.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && is_digit(a[ie])) ++ie;
      while (je < b.size() && is_digit(b[je])) ++je;
      const std::size_t ia = std::min(a.find_first_not_of('0', i), ie), jb = std::min(b.find_first_not_of('0', j), je);
      if (ie - ia != je - jb) return ie - ia < je - jb;  // fewer significant digits = smaller
      const int c = a.compare(ia, ie - ia, b, jb, je - jb);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return a < b;  // equal but for zero padding: still a total order
}

}  // namespace

FrameList list_frames(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw UsageError("--images " + folder + ": not a folder");
  std::vector<std::string> names;
  FrameList out;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    if (!is_image(e.path())) continue;
    std::error_code status;
    if (e.is_regular_file(status)) {  // follows symbolic links
      names.push_back(e.path().filename().string());
    } else if (e.is_symlink(status)) {
      out.skipped.push_back(e.path().string() + ": a symbolic link to nothing readable (" +
                            fs::read_symlink(e.path(), status).string() + ")");
    } else if (e.is_directory(status)) {
      out.skipped.push_back(e.path().string() + ": a folder, not an image file");
    } else {
      out.skipped.push_back(e.path().string() + ": not a regular file");
    }
  }
  if (names.empty()) throw UsageError("--images " + folder + ": no .png, .jpg or .bmp images in the folder");
  std::sort(names.begin(), names.end(), natural_less);
  std::sort(out.skipped.begin(), out.skipped.end());
  for (const std::string& n : names) out.frames.push_back((fs::path(folder) / n).string());
  return out;
}

std::vector<RobotState> read_odometry_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the odometry file");
  std::vector<RobotState> out;
  std::string line;
  int number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::vector<double> values;
    std::stringstream cells(line);
    std::string cell;
    bool numeric = true;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
      if (end == cell.c_str() || (end != nullptr && *end != '\0')) numeric = false;
      values.push_back(v);
    }
    const bool header = first_content && !numeric;
    first_content = false;
    if (header) continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!numeric || values.size() < 4 || values.size() > 6 || values.size() == 5)
      throw std::runtime_error(where + "expected time,x,y,yaw or time,x,y,yaw,v,omega (numbers), got '" + line + "'");
    for (double v : values)
      if (!std::isfinite(v)) throw std::runtime_error(where + "non-finite value in '" + line + "'");
    RobotState s;
    s.time = values[0];
    s.pose = {values[1], values[2], values[3]};
    if (values.size() == 6) {
      s.v = values[4];
      s.omega = values[5];
    }
    if (!out.empty() && !(s.time > out.back().time))
      throw std::runtime_error(where + "time " + std::to_string(s.time) + " does not increase");
    out.push_back(s);
  }
  if (out.empty()) throw std::runtime_error(path + ": no odometry rows");
  return out;
}

}  // namespace saferpath::cli
