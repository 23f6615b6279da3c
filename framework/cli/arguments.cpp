#include "arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace saferpath::cli {

std::string Arguments::value(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

const std::vector<std::string>& Arguments::values(const std::string& name) const {
  static const std::vector<std::string> kNone;
  const auto it = options.find(name);
  return it == options.end() ? kNone : it->second;
}

long Arguments::integer(const std::string& name, long fallback, long lo, long hi) const {
  if (!options.count(name)) return fallback;
  const std::string text = value(name);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    throw UsageError(name + " takes a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", got '" + text + "'");
  return v;
}

double Arguments::number(const std::string& name, double fallback, double lo, double hi) const {
  if (!options.count(name)) return fallback;
  const std::string text = value(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
    throw UsageError(name + " takes a number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
                     text + "'");
  return v;
}

Arguments parse_arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                          const std::set<std::string>& flags) {
  Arguments out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 2 || a.compare(0, 2, "--") != 0) {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a, inline_value;
    const std::size_t eq = a.find('=');
    const bool has_inline = eq != std::string::npos;
    if (has_inline) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
    }
    if (valued.count(name)) {
      if (has_inline) {
        out.options[name].push_back(inline_value);
      } else if (i + 1 < args.size()) {
        out.options[name].push_back(args[++i]);
      } else {
        throw UsageError(name + " needs a value");
      }
    } else if (flags.count(name) && !has_inline) {
      out.switches.insert(name);
    } else {
      throw UsageError("unknown option " + name);
    }
  }
  return out;
}

LoopRates loop_rates(const Arguments& args) {
  LoopRates r;
  r.frame_rate = args.number("--frame-rate", 2.0, 0.01, 1000.0);
  r.control_rate = args.number("--control-rate", 10.0, 0.01, 10000.0);
  if (r.control_rate < r.frame_rate) throw UsageError("--control-rate must be >= --frame-rate");
  return r;
}

}  // namespace saferpath::cli
