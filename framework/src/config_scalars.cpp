#include "config_scalars.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include <yaml-cpp/yaml.h>

namespace saferpath {

bool parse_number(const ConfigNode& node, double& out) {
  if (!node.is_scalar() || node.quoted() || node.text().empty()) return false;
  const std::string& t = node.text();
  if (t == ".inf" || t == ".Inf" || t == ".INF" || t == "+.inf") {
    out = HUGE_VAL;
    return true;
  }
  if (t == "-.inf" || t == "-.Inf" || t == "-.INF") {
    out = -HUGE_VAL;
    return true;
  }
  if (t == ".nan" || t == ".NaN" || t == ".NAN") {
    out = std::nan("");
    return true;
  }
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  // strtod accepts "inf", "nan" and hex floats; YAML numbers are decimal only.
  const bool decimal = t.find_first_not_of("+-0123456789.eE") == std::string::npos;
  return decimal && end == t.c_str() + t.size() && errno != ERANGE;
}

bool parse_integer(const ConfigNode& node, std::int64_t& out) {
  if (!node.is_scalar() || node.quoted() || node.text().empty()) return false;
  const std::string& t = node.text();
  if (t.find_first_not_of("+-0123456789") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size() || errno == ERANGE) return false;
  out = v;
  return true;
}

bool parse_bool(const ConfigNode& node, bool& out) {
  if (!node.is_scalar() || node.quoted()) return false;
  return YAML::convert<bool>::decode(YAML::Node(node.text()), out);
}

}  // namespace saferpath
