#include "saferpath/experiment/method_selection.h"

#include <fnmatch.h>

#include <sstream>
#include <stdexcept>

namespace saferpath::experiment {
namespace {

std::vector<std::string> split_on_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

bool matches(const std::string& pattern, const std::string& name) {
  return ::fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

}  // namespace

std::vector<std::string> method_selection_overrides(const std::vector<std::string>& methods,
                                                    const std::string& selection) {
  const std::vector<std::string> patterns = split_on_commas(selection);
  if (patterns.empty()) throw std::invalid_argument("--methods: empty; name at least one of: " + listed(methods));
  for (const std::string& pattern : patterns) {
    if (pattern.empty())
      throw std::invalid_argument("--methods '" + selection + "': an empty entry; the experiment's methods: " +
                                  listed(methods));
    bool any = false;
    for (const std::string& name : methods) any = any || matches(pattern, name);
    if (!any)
      throw std::invalid_argument("--methods '" + selection + "': no method matches '" + pattern +
                                  "'; the experiment's methods: " + listed(methods));
  }
  std::vector<std::string> overrides;
  for (const std::string& name : methods) {
    bool kept = false;
    for (const std::string& pattern : patterns) kept = kept || matches(pattern, name);
    if (!kept) overrides.push_back("methods." + name + "=null");
  }
  return overrides;
}

}  // namespace saferpath::experiment
