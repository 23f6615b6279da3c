#pragma once
// The experiment runner's one-line progress report.

#include <cstddef>
#include <string>
#include <vector>

namespace saferpath::experiment {

// One method's running tally.
struct MethodProgress {
  std::string name;   // the method's key in `methods:`
  int successes = 0;  // among its finished trials
  int finished = 0;
};

// "[3/20 trials] 41 s, ETA 4 min; baseline 33% saferpath 100%": trials count when all their
// methods have finished; no ETA before one pair has ("ETA -"). At most `width` characters
// (methods become m1, m2, ... in file order when their names do not fit, then the line is cut),
// so an in-place redraw never wraps on a terminal of that width.
std::string progress_line(int trials_done, int trials_total, double elapsed_s, double eta_s, bool eta_known,
                          const std::vector<MethodProgress>& methods, std::size_t width = 79);

// "41 s", "4 min", "2 h 05 min".
std::string duration_text(double seconds);

}  // namespace saferpath::experiment
