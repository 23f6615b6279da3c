#pragma once
// A small command-line parser: positionals, valued options (repeatable) and switches.

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace saferpath::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;  // "--set" -> values in order
  std::set<std::string> switches;                            // "--quiet"

  bool has(const std::string& name) const { return switches.count(name) || options.count(name); }
  // Last value of a valued option, or `fallback`.
  std::string value(const std::string& name, const std::string& fallback = "") const;
  const std::vector<std::string>& values(const std::string& name) const;
  // Integer value of an option within [lo, hi]; throws UsageError naming the option.
  long integer(const std::string& name, long fallback, long lo, long hi) const;
  double number(const std::string& name, double fallback, double lo, double hi) const;
};

// The camera and tracker rates of an offline loop (dry-run, replay).
struct LoopRates {
  double frame_rate = 2.0;     // --frame-rate, Hz
  double control_rate = 10.0;  // --control-rate, Hz, >= frame_rate
};

// Reads --frame-rate (default 2) and --control-rate (default 10); throws UsageError when a value
// is out of range or the control rate is below the frame rate.
LoopRates loop_rates(const Arguments& args);

// Parses `args`. `valued` options take the next word (or --name=value); `flags` take none.
// Unknown options are a UsageError.
Arguments parse_arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                          const std::set<std::string>& flags);

}  // namespace saferpath::cli
