#include "saferpath/config_validation.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "parameters_internal.h"
#include "saferpath/plugin_registry.h"

namespace saferpath {
namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = up;
    }
  }
  return row[b.size()];
}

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

// Checks a number against the spec's bounds; returns the rule it breaks or "".
std::string bound_violation(const ParameterSpec& spec, double v) {
  if (!std::isfinite(v)) return "must be a finite number";
  const double lo = spec.checked_lower(), hi = spec.checked_upper();
  const bool below = spec.lower() && spec.lower_exclusive() ? !(v > lo) : !(v >= lo);
  const bool above = spec.upper() && spec.upper_exclusive() ? !(v < hi) : !(v <= hi);
  if (below || above) return "out of range: must be in " + spec.bounds_text();
  return "";
}

std::string resolve_path(const std::string& text, const SourceLocation& where) {
  if (text.empty()) return text;
  fs::path p(text);
  if (p.is_relative() && where.line > 0) p = fs::path(where.file).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

std::string type_expectation(const ParameterSpec& spec) {
  switch (spec.type()) {
    case ParamType::kBool: return "wrong type: expected true or false";
    case ParamType::kInt: return "wrong type: expected an integer";
    case ParamType::kDouble: return "wrong type: expected a number";
    case ParamType::kString: return "wrong type: expected a string";
    case ParamType::kPath: return "wrong type: expected a file path";
    case ParamType::kEnum: return "wrong type: expected one of: " + join(spec.choices());
    case ParamType::kDoubles: return "wrong type: expected a list of numbers, e.g. [1.0, 2.0]";
    case ParamType::kStrings: return "wrong type: expected a list of strings";
    case ParamType::kPoints: return "wrong type: expected a list of [x, y] points, e.g. [[0, 0], [0.5, 0]]";
    case ParamType::kSection: return "wrong type: expected a mapping of keys";
    case ParamType::kSectionList: return "wrong type: expected a list of mappings";
    case ParamType::kSectionMap: return "wrong type: expected a mapping of names to mappings";
    case ParamType::kPlugin: return "wrong type: expected a plugin name or {plugin: NAME, ...}";
  }
  return "wrong type";
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, std::min(word.size(), best.size()) / 3);
  if (best_distance <= limit) return best;
  // An abbreviation ("passthru" for "passthrough") shares a long prefix.
  for (const std::string& c : candidates) {
    std::size_t common = 0;
    while (common < word.size() && common < c.size() && word[common] == c[common]) ++common;
    if (common >= 4 && common * 3 >= word.size() * 2) return c;
  }
  return "";
}

Parameters ParameterValidator::validate(const ConfigNode& node, const ParameterSchema& schema,
                                        const std::string& key_path, DiagnosticList& diagnostics) const {
  auto data = std::make_shared<Parameters::Data>();
  data->key_path = key_path;
  data->location = node.location();
  data->schema = schema;
  const std::size_t errors_before = diagnostics.size();

  if (!node.is_map() && !node.is_null()) {
    diagnostics.add(node.location(), key_path, node.summary(), "wrong type: expected a mapping of keys");
    return Parameters(data);
  }

  std::vector<std::string> valid;
  for (const ParameterSpec& s : schema.specs()) valid.push_back(s.name());
  for (const ConfigNode::Entry& e : node.entries()) {
    if (schema.find(e.key) != nullptr) continue;
    const std::string near = nearest_name(e.key, valid);
    std::string rule = "unknown key";
    if (!near.empty()) rule += " (did you mean '" + near + "'?)";
    rule += valid.empty() ? "; this block takes no keys" : "; valid keys: " + join(valid);
    diagnostics.add(e.key_location, child_path(key_path, e.key), "", rule);
  }

  for (const ParameterSpec& spec : schema.specs()) {
    const std::string path = child_path(key_path, spec.name());
    const ConfigNode* value = node.is_map() ? node.find(spec.name()) : nullptr;
    Parameters::StoredValue stored;
    stored.type = spec.type();
    stored.location = value ? value->location() : node.location();
    stored.given = value != nullptr;
    stored.present = true;

    const auto fail = [&](const std::string& rule) {
      diagnostics.add(value ? value->location() : node.location(), path, value ? value->summary() : "", rule);
    };

    const bool container = spec.type() == ParamType::kSection || spec.type() == ParamType::kSectionList ||
                           spec.type() == ParamType::kSectionMap;
    if (value == nullptr || (value->is_null() && !container)) {
      if (value != nullptr && spec.is_required()) {
        fail("no value given; required (" + std::string(to_string(spec.type())) + ": " + spec.description() + ")");
        continue;
      }
      if (spec.is_required()) {
        fail("missing required key (" + std::string(to_string(spec.type())) + ": " + spec.description() + ")");
        continue;
      }
      if (spec.type() == ParamType::kSection && spec.is_optional()) {
        stored.present = false;  // an optional section left out
      } else if (spec.type() == ParamType::kSection) {
        stored.value = validate(ConfigNode::null(node.location()), *spec.section(), path, diagnostics);
      } else if (spec.type() == ParamType::kSectionList) {
        stored.value = std::vector<Parameters>{};
      } else if (spec.type() == ParamType::kSectionMap) {
        stored.value = std::vector<std::pair<std::string, Parameters>>{};
      } else if (spec.type() == ParamType::kPlugin) {
        ConfigNode shorthand = ConfigNode::scalar(spec.default_plugin(), node.location());
        stored.value = validate_plugin(shorthand, spec.plugin_interface(), path, diagnostics);
      } else if (!spec.has_default()) {
        stored.present = false;  // optional, left out
      } else {
        std::visit([&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (!std::is_same_v<T, std::monostate>) stored.value = v;
        }, spec.default_val());
        if (spec.type() == ParamType::kPath)
          stored.value = resolve_path(std::get<std::string>(stored.value), SourceLocation{});
      }
      stored.given = false;
      data->values[spec.name()] = std::move(stored);
      continue;
    }

    const ConfigNode& v = *value;
    switch (spec.type()) {
      case ParamType::kBool: {
        bool b = false;
        if (!parse_bool(v, b)) { fail(type_expectation(spec)); continue; }
        stored.value = b;
        break;
      }
      case ParamType::kInt: {
        std::int64_t i = 0;
        if (!parse_integer(v, i)) { fail(type_expectation(spec)); continue; }
        const std::string broken = bound_violation(spec, static_cast<double>(i));
        if (!broken.empty()) { fail(broken); continue; }
        stored.value = i;
        break;
      }
      case ParamType::kDouble: {
        double d = 0;
        if (!parse_number(v, d)) { fail(type_expectation(spec)); continue; }
        const std::string broken = bound_violation(spec, d);
        if (!broken.empty()) { fail(broken); continue; }
        stored.value = d;
        break;
      }
      case ParamType::kString:
      case ParamType::kPath:
      case ParamType::kEnum: {
        if (!v.is_scalar()) { fail(type_expectation(spec)); continue; }
        if (spec.type() == ParamType::kEnum &&
            std::find(spec.choices().begin(), spec.choices().end(), v.text()) == spec.choices().end()) {
          const std::string near = nearest_name(v.text(), spec.choices());
          fail("must be one of: " + join(spec.choices()) + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
          continue;
        }
        stored.value = spec.type() == ParamType::kPath ? resolve_path(v.text(), v.location()) : v.text();
        break;
      }
      case ParamType::kDoubles:
      case ParamType::kStrings:
      case ParamType::kPoints: {
        if (!v.is_sequence()) { fail(type_expectation(spec)); continue; }
        const std::size_t n = v.items().size();
        if (n < spec.min_length() || n > spec.max_length()) {
          fail("wrong length " + std::to_string(n) + ": must have " + spec.length_text());
          continue;
        }
        bool ok = true;
        std::vector<double> numbers;
        std::vector<std::string> strings;
        std::vector<Point2> points;
        for (std::size_t i = 0; i < n && ok; ++i) {
          const ConfigNode& item = v.items()[i];
          const std::string item_path = path + "[" + std::to_string(i) + "]";
          const auto item_fail = [&](const std::string& rule) {
            diagnostics.add(item.location(), item_path, item.summary(), rule);
            ok = false;
          };
          if (spec.type() == ParamType::kStrings) {
            if (!item.is_scalar()) item_fail("wrong type: expected a string");
            else strings.push_back(item.text());
          } else if (spec.type() == ParamType::kDoubles) {
            double d = 0;
            if (!parse_number(item, d)) { item_fail("wrong type: expected a number"); continue; }
            const std::string broken = bound_violation(spec, d);
            if (!broken.empty()) item_fail(broken);
            else numbers.push_back(d);
          } else {
            double x = 0, y = 0;
            if (!item.is_sequence() || item.items().size() != 2 || !parse_number(item.items()[0], x) ||
                !parse_number(item.items()[1], y)) {
              item_fail("wrong type: expected a point [x, y] of two numbers");
            } else if (!std::isfinite(x) || !std::isfinite(y)) {
              item_fail("must be finite");
            } else if (const std::string broken = bound_violation(spec, std::abs(x) > std::abs(y) ? x : y);
                       !broken.empty()) {
              item_fail(broken + " (each coordinate)");
            } else {
              points.push_back({x, y});
            }
          }
        }
        if (!ok) continue;
        if (spec.type() == ParamType::kDoubles) stored.value = std::move(numbers);
        else if (spec.type() == ParamType::kStrings) stored.value = std::move(strings);
        else stored.value = std::move(points);
        break;
      }
      case ParamType::kSection:
        stored.value = validate(v, *spec.section(), path, diagnostics);
        break;
      case ParamType::kSectionList: {
        if (!v.is_sequence() && !v.is_null()) { fail(type_expectation(spec)); continue; }
        std::vector<Parameters> items;
        for (std::size_t i = 0; i < v.items().size(); ++i)
          items.push_back(validate(v.items()[i], *spec.section(), path + "[" + std::to_string(i) + "]", diagnostics));
        stored.value = std::move(items);
        break;
      }
      case ParamType::kSectionMap: {
        if (!v.is_map() && !v.is_null()) { fail(type_expectation(spec)); continue; }
        std::vector<std::pair<std::string, Parameters>> items;
        for (const ConfigNode::Entry& e : v.entries())
          items.emplace_back(e.key, validate(e.value, *spec.section(), path + "." + e.key, diagnostics));
        stored.value = std::move(items);
        break;
      }
      case ParamType::kPlugin:
        stored.value = validate_plugin(v, spec.plugin_interface(), path, diagnostics);
        break;
    }
    data->values[spec.name()] = std::move(stored);
  }
  // The schema's rules across parameters, on a block whose values all validated.
  if (diagnostics.size() == errors_before && !schema.checks().empty()) {
    const Parameters validated(data);
    for (const auto& check : schema.checks()) {
      try {
        check(validated);
      } catch (const ConfigError& e) {
        for (const ConfigDiagnostic& d : e.diagnostics()) diagnostics.add(d);
      }
    }
  }
  return Parameters(data);
}

PluginBlock ParameterValidator::validate_plugin(const ConfigNode& node, InterfaceKind kind,
                                                const std::string& key_path,
                                                DiagnosticList& diagnostics) const {
  PluginBlock block;
  block.kind = kind;
  block.location = node.location();
  const ConfigNode* name_node = nullptr;
  if (node.is_scalar()) {
    name_node = &node;
  } else if (node.is_map()) {
    name_node = node.find("plugin");
    if (name_node == nullptr) {
      diagnostics.add(node.location(), key_path + ".plugin", "",
                      std::string("missing required key: which ") + to_string(kind) + " plugin to use");
      return block;
    }
  } else {
    diagnostics.add(node.location(), key_path, node.summary(),
                    "wrong type: expected a plugin name or {plugin: NAME, ...}");
    return block;
  }
  const std::string name_path = node.is_map() ? key_path + ".plugin" : key_path;
  if (!name_node->is_scalar() || name_node->text().empty()) {
    diagnostics.add(name_node->location(), name_path, name_node->summary(), "wrong type: expected a plugin name");
    return block;
  }
  block.plugin = name_node->text();
  if (registry_ == nullptr) {
    diagnostics.add(name_node->location(), name_path, block.plugin, "no plugin registry to resolve plugins");
    return block;
  }
  const PluginInfo* info = nullptr;
  try {
    info = &registry_->get(kind, block.plugin);
  } catch (const PluginError& e) {
    diagnostics.add(name_node->location(), name_path, block.plugin, e.what());
    return block;
  }
  ConfigNode parameters = node.is_map() ? node : ConfigNode::map(node.location());
  parameters.erase("plugin");
  block.parameters = validate(parameters, info->schema, key_path, diagnostics);
  return block;
}

Parameters ParameterValidator::validate_or_throw(const ConfigNode& root, const ParameterSchema& schema) const {
  DiagnosticList diagnostics;
  Parameters result = validate(root, schema, "", diagnostics);
  diagnostics.throw_if_any();
  return result;
}

// ---------------------------------------------------------------- back to configuration

namespace {

bool plain_text_is_string(const std::string& s) {
  if (s.empty()) return false;
  double d;
  std::int64_t i;
  bool b;
  const ConfigNode n = ConfigNode::scalar(s, {});
  if (parse_number(n, d) || parse_integer(n, i) || parse_bool(n, b)) return false;
  if (s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
  return s.find_first_of(":#{}[],&*!|>'\"%@`") == std::string::npos && s.front() != '-' && s.front() != ' ' &&
         s.back() != ' ';
}

ConfigNode text_node(const std::string& s, const SourceLocation& where) {
  return ConfigNode::scalar(s, where, !plain_text_is_string(s));
}

ConfigNode plugin_node(const PluginBlock& block) {
  ConfigNode out = to_config_node(block.parameters);
  ConfigNode with_name = ConfigNode::map(block.location);
  with_name.set("plugin", text_node(block.plugin, block.location), block.location);
  for (const ConfigNode::Entry& e : out.entries()) with_name.set(e.key, e.value, e.key_location);
  return with_name;
}

}  // namespace

ConfigNode to_config_node(const Parameters& parameters) {
  ConfigNode out = ConfigNode::map(parameters.location());
  for (const ParameterSpec& spec : parameters.schema().specs()) {
    const Parameters::StoredValue* v = parameters.find_stored(spec.name());
    if (v == nullptr || !v->present) continue;
    const SourceLocation& where = v->location;
    ConfigNode node;
    switch (spec.type()) {
      case ParamType::kBool: node = ConfigNode::scalar(std::get<bool>(v->value) ? "true" : "false", where); break;
      case ParamType::kInt: node = ConfigNode::scalar(std::to_string(std::get<std::int64_t>(v->value)), where); break;
      case ParamType::kDouble: node = ConfigNode::scalar(format_double(std::get<double>(v->value)), where); break;
      case ParamType::kString:
      case ParamType::kPath:
      case ParamType::kEnum: node = text_node(std::get<std::string>(v->value), where); break;
      case ParamType::kDoubles:
        node = ConfigNode::sequence(where);
        for (double d : std::get<std::vector<double>>(v->value))
          node.items().push_back(ConfigNode::scalar(format_double(d), where));
        break;
      case ParamType::kStrings:
        node = ConfigNode::sequence(where);
        for (const std::string& s : std::get<std::vector<std::string>>(v->value)) node.items().push_back(text_node(s, where));
        break;
      case ParamType::kPoints:
        node = ConfigNode::sequence(where);
        for (const Point2& p : std::get<std::vector<Point2>>(v->value)) {
          ConfigNode pair = ConfigNode::sequence(where);
          pair.items().push_back(ConfigNode::scalar(format_double(p.x), where));
          pair.items().push_back(ConfigNode::scalar(format_double(p.y), where));
          node.items().push_back(std::move(pair));
        }
        break;
      case ParamType::kSection: node = to_config_node(std::get<Parameters>(v->value)); break;
      case ParamType::kSectionList:
        node = ConfigNode::sequence(where);
        for (const Parameters& item : std::get<std::vector<Parameters>>(v->value))
          node.items().push_back(to_config_node(item));
        break;
      case ParamType::kSectionMap:
        node = ConfigNode::map(where);
        for (const auto& [key, item] : std::get<std::vector<std::pair<std::string, Parameters>>>(v->value))
          node.set(key, to_config_node(item), item.location());
        break;
      case ParamType::kPlugin: node = plugin_node(std::get<PluginBlock>(v->value)); break;
    }
    out.set(spec.name(), std::move(node), where);
  }
  return out;
}

std::string Parameters::value_text(const std::string& name) const {
  if (!has(name)) return "";
  const ConfigNode node = to_config_node(*this);
  const ConfigNode* v = node.find(name);
  return v ? v->summary() : "";
}

}  // namespace saferpath
