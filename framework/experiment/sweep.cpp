#include "saferpath/experiment/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "saferpath/config_error.h"

namespace saferpath::experiment {
namespace {

constexpr const char* kSweepKey = "sweep";
// A range's last value may overshoot `to` by this fraction of a step (0.1 + 0.1 + 0.1 > 0.3).
constexpr double kRangeSlack = 1e-9;

[[noreturn]] void fail(const SourceLocation& where, const std::string& key, const std::string& value,
                       const std::string& rule) {
  throw ConfigError(ConfigDiagnostic{where, key, value, rule});
}

// One swept key and the values it takes.
struct Axis {
  std::string path;                 // e.g. pipeline.refiner.threshold
  SourceLocation key_location;
  std::vector<ConfigNode> values;
  std::vector<std::string> texts;   // each value as it goes into names and labels
  std::string short_key;            // the shortest dotted suffix that tells the axes apart
};

bool parse_number(const ConfigNode& node, double& value) {
  if (!node.is_scalar() || node.quoted() || node.text().empty()) return false;
  char* end = nullptr;
  value = std::strtod(node.text().c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(value);
}

bool is_integer_text(const std::string& text) {
  std::size_t i = text[0] == '-' || text[0] == '+' ? 1 : 0;
  if (i >= text.size()) return false;
  for (; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

std::string number_text(double value, bool integer) {
  char buffer[64];
  if (integer) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.12g", value);
  }
  return buffer;
}

// The values of `{from, to, step}` or `{from, to, count}`, as scalar nodes at the range's place.
std::vector<ConfigNode> range_values(const ConfigNode& range, const std::string& key) {
  for (const ConfigNode::Entry& e : range.entries())
    if (e.key != "from" && e.key != "to" && e.key != "step" && e.key != "count")
      fail(e.key_location, key + "." + e.key, e.value.summary(), "unknown key in a range (from, to, and step or count)");
  const ConfigNode* from = range.find("from");
  const ConfigNode* to = range.find("to");
  const ConfigNode* step = range.find("step");
  const ConfigNode* count = range.find("count");
  if (from == nullptr || to == nullptr) fail(range.location(), key, range.summary(), "a range needs `from` and `to`");
  if ((step == nullptr) == (count == nullptr))
    fail(range.location(), key, range.summary(), "a range needs exactly one of `step` and `count`");
  double a = 0, b = 0;
  if (!parse_number(*from, a)) fail(from->location(), key + ".from", from->summary(), "must be a number");
  if (!parse_number(*to, b)) fail(to->location(), key + ".to", to->summary(), "must be a number");
  if (a > b) fail(to->location(), key + ".to", to->summary(), "must be >= from (" + from->text() + ")");
  std::vector<double> values;
  bool integer = is_integer_text(from->text()) && is_integer_text(to->text());
  if (step != nullptr) {
    double d = 0;
    if (!parse_number(*step, d) || d <= 0) fail(step->location(), key + ".step", step->summary(), "must be a number > 0");
    integer = integer && is_integer_text(step->text());
    const double n = std::floor((b - a) / d + kRangeSlack);
    if (n + 1 > static_cast<double>(kMaxSweepCombinations))
      fail(step->location(), key + ".step", step->summary(),
           "gives more than " + std::to_string(kMaxSweepCombinations) + " values");
    for (int i = 0; i <= static_cast<int>(n); ++i) values.push_back(a + i * d);
  } else {
    double n = 0;
    if (!parse_number(*count, n) || !is_integer_text(count->text()) || n < 1 ||
        n > static_cast<double>(kMaxSweepCombinations))
      fail(count->location(), key + ".count", count->summary(),
           "must be a whole number in [1, " + std::to_string(kMaxSweepCombinations) + "]");
    if (n == 1 && a != b) fail(count->location(), key + ".count", count->summary(), "must be >= 2 when from != to");
    const int k = static_cast<int>(n);
    integer = integer && (k == 1 || std::fmod(b - a, k - 1) == 0);
    for (int i = 0; i < k; ++i) values.push_back(k == 1 ? a : a + (b - a) * i / (k - 1));
  }
  std::vector<ConfigNode> nodes;
  for (double v : values) nodes.push_back(ConfigNode::scalar(number_text(v, integer), range.location()));
  return nodes;
}

// How a value appears in method names and labels.
std::string value_text(const ConfigNode& value, std::size_t index) {
  if (value.is_scalar()) return value.text();
  if (value.is_map()) {
    const ConfigNode* plugin = value.find("plugin");
    if (plugin != nullptr && plugin->is_scalar()) return plugin->text();
  }
  return "v" + std::to_string(index);
}

// A method-name piece: letters, digits, '_' and '-' kept, '.' as 'p', anything else '_'.
std::string name_piece(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    out += keep ? c : (c == '.' ? 'p' : '_');
  }
  return out;
}

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(path.substr(start, dot - start));
  parts.push_back(path.substr(start));
  return parts;
}

// The last n dotted parts of `path`.
std::string suffix(const std::string& path, std::size_t n) {
  const std::vector<std::string> parts = split_dots(path);
  std::string out;
  for (std::size_t i = parts.size() > n ? parts.size() - n : 0; i < parts.size(); ++i)
    out += (out.empty() ? "" : ".") + parts[i];
  return out;
}

void assign_short_keys(std::vector<Axis>& axes) {
  for (Axis& axis : axes) {
    const std::size_t depth = split_dots(axis.path).size();
    for (std::size_t n = 1; n <= depth; ++n) {
      bool unique = true;
      for (const Axis& other : axes)
        if (&other != &axis && suffix(other.path, n) == suffix(axis.path, n)) unique = false;
      axis.short_key = suffix(axis.path, n);
      if (unique) break;
    }
  }
}

bool is_range(const ConfigNode& node) { return node.is_map() && (node.find("from") != nullptr || node.find("to") != nullptr); }

// One swept key and its values (a list, or a range) at `path`.
Axis read_axis(const std::string& path, const SourceLocation& key_location, const ConfigNode& values) {
  const std::string key = "sweep.parameters." + path;
  Axis axis;
  axis.path = path;
  axis.key_location = key_location;
  for (const std::string& part : split_dots(path))
    if (part.empty()) fail(key_location, key, "", "empty key in the key path");
  if (values.is_sequence()) {
    if (values.items().empty()) fail(values.location(), key, "[]", "needs at least one value");
    axis.values = values.items();
  } else if (is_range(values)) {
    axis.values = range_values(values, key);
  } else {
    fail(values.location(), key, values.summary(), "must be a list of values or a range {from, to, step|count}");
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    axis.texts.push_back(value_text(axis.values[i], i));
    if (!seen.insert(name_piece(axis.texts.back())).second)
      fail(axis.values[i].location(), key, axis.texts.back(), "two values give the same method name; list each value once");
  }
  return axis;
}

// Dotted keys and nested maps name the same key (`a.b: [..]` = `a: {b: [..]}`, so `--set
// sweep.parameters.a.b=[..]` works); a key given twice keeps its first place and its last values.
void collect_axes(const ConfigNode& node, const std::string& prefix, std::vector<Axis>& axes) {
  for (const ConfigNode::Entry& e : node.entries()) {
    const std::string path = prefix.empty() ? e.key : prefix + "." + e.key;
    if (e.value.is_map() && !is_range(e.value) && !e.value.entries().empty()) {
      collect_axes(e.value, path, axes);
      continue;
    }
    Axis axis = read_axis(path, e.key_location, e.value);
    bool replaced = false;
    for (Axis& existing : axes)
      if (existing.path == axis.path) {
        existing = std::move(axis);
        replaced = true;
        break;
      }
    if (!replaced) axes.push_back(std::move(axis));
  }
}

std::vector<Axis> read_axes(const ConfigNode& parameters) {
  if (!parameters.is_map() || parameters.entries().empty())
    fail(parameters.location(), "sweep.parameters", parameters.summary(),
         "must map config keys (under the method, e.g. pipeline.refiner.threshold) to their values");
  std::vector<Axis> axes;
  collect_axes(parameters, "", axes);
  assign_short_keys(axes);
  return axes;
}

std::string label_of(const ConfigNode& method, const std::string& name) {
  const ConfigNode* label = method.is_map() ? method.find("label") : nullptr;
  return label != nullptr && label->is_scalar() && !label->text().empty() ? label->text() : name;
}

}  // namespace

void expand_sweep(ConfigNode& tree) {
  const ConfigNode* found = tree.is_map() ? tree.find(kSweepKey) : nullptr;
  if (found == nullptr) return;
  const ConfigNode sweep = *found;
  tree.erase(kSweepKey);
  if (!sweep.is_map()) fail(sweep.location(), kSweepKey, sweep.summary(), "must be a mapping (methods, keep_base, parameters)");
  for (const ConfigNode::Entry& e : sweep.entries())
    if (e.key != "methods" && e.key != "keep_base" && e.key != "parameters")
      fail(e.key_location, std::string(kSweepKey) + "." + e.key, e.value.summary(),
           "unknown key (sweep takes methods, keep_base, parameters)");
  ConfigNode* methods = tree.find("methods");
  if (methods == nullptr || !methods->is_map()) fail(sweep.location(), kSweepKey, "", "needs the experiment's `methods:`");

  const ConfigNode* parameters = sweep.find("parameters");
  if (parameters == nullptr) fail(sweep.location(), "sweep.parameters", "", "is required");
  const std::vector<Axis> axes = read_axes(*parameters);
  std::size_t combinations = 1;
  for (const Axis& axis : axes) {
    combinations *= axis.values.size();
    if (combinations > kMaxSweepCombinations)
      fail(parameters->location(), "sweep.parameters", parameters->summary(),
           "expands to more than " + std::to_string(kMaxSweepCombinations) + " combinations");
  }

  bool keep_base = false;
  if (const ConfigNode* keep = sweep.find("keep_base")) {
    if (!keep->is_scalar() || (keep->text() != "true" && keep->text() != "false"))
      fail(keep->location(), "sweep.keep_base", keep->summary(), "must be true or false");
    keep_base = keep->text() == "true";
  }
  std::set<std::string> varied;
  if (const ConfigNode* names = sweep.find("methods")) {
    if (!names->is_sequence() || names->items().empty())
      fail(names->location(), "sweep.methods", names->summary(), "must be a non-empty list of method names");
    for (const ConfigNode& n : names->items()) {
      if (!n.is_scalar() || methods->find(n.text()) == nullptr || methods->find(n.text())->is_null())
        fail(n.location(), "sweep.methods", n.summary(), "is not a method of this experiment's `methods:`");
      varied.insert(n.text());
    }
  } else {
    for (const ConfigNode::Entry& e : methods->entries()) varied.insert(e.key);
  }

  std::vector<ConfigNode::Entry> expanded;
  std::set<std::string> names;
  for (const ConfigNode::Entry& e : methods->entries()) names.insert(e.key);
  for (const ConfigNode::Entry& method : methods->entries()) {
    if (!varied.count(method.key) || method.value.is_null()) {
      expanded.push_back(method);
      continue;
    }
    if (keep_base) expanded.push_back(method);
    const std::string label = label_of(method.value, method.key);
    std::vector<std::size_t> index(axes.size(), 0);
    for (std::size_t c = 0; c < combinations; ++c) {
      ConfigNode copy = method.value.is_map() ? method.value : ConfigNode::map(method.key_location);
      std::string name = method.key, settings;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const Axis& axis = axes[a];
        ConfigLoader::set_at_path(copy, axis.path, axis.values[index[a]], axis.key_location);
        std::string key = axis.short_key;
        std::replace(key.begin(), key.end(), '.', '_');
        name += "__" + name_piece(key) + "_" + name_piece(axis.texts[index[a]]);
        settings += (settings.empty() ? "" : ", ") + axis.short_key + "=" + axis.texts[index[a]];
      }
      copy.set("label", ConfigNode::scalar(label + " (" + settings + ")", method.key_location, true), method.key_location);
      if (!names.insert(name).second)
        fail(method.key_location, "methods." + name, "", "the sweep's method name is already a method of this experiment");
      expanded.push_back({name, method.key_location, std::move(copy)});
      for (std::size_t a = axes.size(); a-- > 0;) {  // row-major: the last key varies fastest
        if (++index[a] < axes[a].values.size()) break;
        index[a] = 0;
      }
    }
  }
  methods->entries() = std::move(expanded);
}

}  // namespace saferpath::experiment
