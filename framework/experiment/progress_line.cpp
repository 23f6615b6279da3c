#include "saferpath/experiment/progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace saferpath::experiment {

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s < 100) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 6000) {
    std::snprintf(text, sizeof text, "%ld min", (s + 30) / 60);
  } else {
    const long minutes = (s + 30) / 60;
    std::snprintf(text, sizeof text, "%ld h %02ld min", minutes / 60, minutes % 60);
  }
  return text;
}

std::string progress_line(int trials_done, int trials_total, double elapsed_s, double eta_s, bool eta_known,
                          const std::vector<MethodProgress>& methods, std::size_t width) {
  const std::string head = "[" + std::to_string(trials_done) + "/" + std::to_string(trials_total) + " trials] " +
                           duration_text(elapsed_s) + ", ETA " + (eta_known ? duration_text(eta_s) : "-") + ";";
  const auto with = [&](bool short_names) {
    std::string line = head;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const MethodProgress& p = methods[m];
      const std::string rate = p.finished ? std::to_string(100 * p.successes / p.finished) + "%" : "-";
      line += " " + (short_names ? "m" + std::to_string(m + 1) : p.name) + " " + rate;
    }
    return line;
  };
  std::string line = with(false);
  if (line.size() > width) line = with(true);
  if (line.size() > width) line.resize(width);
  return line;
}

}  // namespace saferpath::experiment
