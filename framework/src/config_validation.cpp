#include "saferpath/config_validation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "config_scalars.h"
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

bool is_container(ParamType type) {
  return type == ParamType::kSection || type == ParamType::kSectionList || type == ParamType::kSectionMap;
}

// One diagnostic per key of `node` that the schema does not name, with the nearest valid key.
void report_unknown_keys(const ConfigNode& node, const ParameterSchema& schema, const std::string& key_path,
                         DiagnosticList& diagnostics) {
  std::vector<std::string> valid;
  for (const ParameterSpec& s : schema.specs()) valid.push_back(s.name());
  for (const ConfigNode::Entry& e : node.entries()) {
    if (schema.find(e.key) != nullptr) continue;
    const auto renamed = std::find_if(schema.renamed().begin(), schema.renamed().end(),
                                      [&](const auto& r) { return r.first == e.key; });
    if (renamed != schema.renamed().end()) {
      diagnostics.add(e.key_location, child_path(key_path, e.key), "", "renamed: use '" + renamed->second + "'");
      continue;
    }
    const std::string near = nearest_name(e.key, valid);
    std::string rule = "unknown key";
    if (!near.empty()) rule += " (did you mean '" + near + "'?)";
    rule += valid.empty() ? "; this block takes no keys" : "; valid keys: " + join(valid);
    diagnostics.add(e.key_location, child_path(key_path, e.key), "", rule);
  }
}

// The schema's rules across parameters (ParameterSchema::add_check), each failure a diagnostic.
void run_schema_checks(const ParameterSchema& schema, const Parameters& validated, DiagnosticList& diagnostics) {
  for (const auto& check : schema.checks()) {
    try {
      check(validated);
    } catch (const ConfigError& e) {
      for (const ConfigDiagnostic& d : e.diagnostics()) diagnostics.add(d);
    }
  }
}

}  // namespace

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
  report_unknown_keys(node, schema, key_path, diagnostics);

  for (const ParameterSpec& spec : schema.specs()) {
    const std::string path = child_path(key_path, spec.name());
    const ConfigNode* value = node.is_map() ? node.find(spec.name()) : nullptr;
    Parameters::StoredValue stored;
    stored.type = spec.type();
    stored.location = value ? value->location() : node.location();
    stored.given = value != nullptr;
    stored.present = true;
    const bool absent = value == nullptr || (value->is_null() && !is_container(spec.type()));
    const bool ok = absent ? store_default(spec, value, node, path, diagnostics, stored)
                           : store_given(spec, *value, path, diagnostics, stored);
    if (ok) data->values[spec.name()] = std::move(stored);
  }
  // The schema's rules across parameters, on a block whose values all validated.
  if (diagnostics.size() == errors_before && !schema.checks().empty())
    run_schema_checks(schema, Parameters(data), diagnostics);
  return Parameters(data);
}

bool ParameterValidator::store_default(const ParameterSpec& spec, const ConfigNode* value, const ConfigNode& block,
                                       const std::string& path, DiagnosticList& diagnostics,
                                       Parameters::StoredValue& stored) const {
  if (spec.is_required()) {
    const std::string what = std::string(to_string(spec.type())) + ": " + spec.description() + ")";
    if (value != nullptr) diagnostics.add(value->location(), path, value->summary(), "no value given; required (" + what);
    else diagnostics.add(block.location(), path, "", "missing required key (" + what);
    return false;
  }
  if (spec.type() == ParamType::kSection && spec.is_optional()) {
    stored.present = false;  // an optional section left out
  } else if (spec.type() == ParamType::kSection) {
    stored.value = validate(ConfigNode::null(block.location()), *spec.section(), path, diagnostics);
  } else if (spec.type() == ParamType::kSectionList) {
    stored.value = std::vector<Parameters>{};
  } else if (spec.type() == ParamType::kSectionMap) {
    stored.value = std::vector<std::pair<std::string, Parameters>>{};
  } else if (spec.type() == ParamType::kPlugin) {
    ConfigNode shorthand = ConfigNode::scalar(spec.default_plugin(), block.location());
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
  return true;
}

bool ParameterValidator::store_given(const ParameterSpec& spec, const ConfigNode& v, const std::string& path,
                                     DiagnosticList& diagnostics, Parameters::StoredValue& stored) const {
  const auto fail = [&](const std::string& rule) {
    diagnostics.add(v.location(), path, v.summary(), rule);
    return false;
  };
  switch (spec.type()) {
    case ParamType::kBool: {
      bool b = false;
      if (!parse_bool(v, b)) return fail(type_expectation(spec));
      stored.value = b;
      return true;
    }
    case ParamType::kInt: {
      std::int64_t i = 0;
      if (!parse_integer(v, i)) return fail(type_expectation(spec));
      if (const std::string broken = bound_violation(spec, static_cast<double>(i)); !broken.empty()) return fail(broken);
      stored.value = i;
      return true;
    }
    case ParamType::kDouble: {
      double d = 0;
      if (!parse_number(v, d)) return fail(type_expectation(spec));
      if (const std::string broken = bound_violation(spec, d); !broken.empty()) return fail(broken);
      stored.value = d;
      return true;
    }
    case ParamType::kString:
    case ParamType::kPath:
    case ParamType::kEnum: {
      if (!v.is_scalar()) return fail(type_expectation(spec));
      if (spec.type() == ParamType::kEnum &&
          std::find(spec.choices().begin(), spec.choices().end(), v.text()) == spec.choices().end()) {
        const std::string near = nearest_name(v.text(), spec.choices());
        return fail("must be one of: " + join(spec.choices()) + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      stored.value = spec.type() == ParamType::kPath ? resolve_path(v.text(), v.location()) : v.text();
      return true;
    }
    case ParamType::kDoubles:
    case ParamType::kStrings:
    case ParamType::kPoints: return store_list(spec, v, path, diagnostics, stored);
    case ParamType::kSection: stored.value = validate(v, *spec.section(), path, diagnostics); return true;
    case ParamType::kSectionList: {
      if (!v.is_sequence() && !v.is_null()) return fail(type_expectation(spec));
      std::vector<Parameters> items;
      for (std::size_t i = 0; i < v.items().size(); ++i)
        items.push_back(validate(v.items()[i], *spec.section(), path + "[" + std::to_string(i) + "]", diagnostics));
      stored.value = std::move(items);
      return true;
    }
    case ParamType::kSectionMap: {
      if (!v.is_map() && !v.is_null()) return fail(type_expectation(spec));
      std::vector<std::pair<std::string, Parameters>> items;
      for (const ConfigNode::Entry& e : v.entries())
        items.emplace_back(e.key, validate(e.value, *spec.section(), path + "." + e.key, diagnostics));
      stored.value = std::move(items);
      return true;
    }
    case ParamType::kPlugin: stored.value = validate_plugin(v, spec.plugin_interface(), path, diagnostics); return true;
  }
  return fail("wrong type");
}

bool ParameterValidator::store_list(const ParameterSpec& spec, const ConfigNode& v, const std::string& path,
                                    DiagnosticList& diagnostics, Parameters::StoredValue& stored) {
  if (!v.is_sequence()) {
    diagnostics.add(v.location(), path, v.summary(), type_expectation(spec));
    return false;
  }
  const std::size_t n = v.items().size();
  if (n < spec.min_length() || n > spec.max_length()) {
    diagnostics.add(v.location(), path, v.summary(), "wrong length " + std::to_string(n) + ": must have " + spec.length_text());
    return false;
  }
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<Point2> points;
  for (std::size_t i = 0; i < n; ++i) {
    const ConfigNode& item = v.items()[i];
    const auto item_fail = [&](const std::string& rule) {
      diagnostics.add(item.location(), path + "[" + std::to_string(i) + "]", item.summary(), rule);
      return false;
    };
    if (spec.type() == ParamType::kStrings) {
      if (!item.is_scalar()) return item_fail("wrong type: expected a string");
      strings.push_back(item.text());
    } else if (spec.type() == ParamType::kDoubles) {
      double d = 0;
      if (!parse_number(item, d)) return item_fail("wrong type: expected a number");
      if (const std::string broken = bound_violation(spec, d); !broken.empty()) return item_fail(broken);
      numbers.push_back(d);
    } else {
      double x = 0, y = 0;
      if (!item.is_sequence() || item.items().size() != 2 || !parse_number(item.items()[0], x) ||
          !parse_number(item.items()[1], y))
        return item_fail("wrong type: expected a point [x, y] of two numbers");
      if (!std::isfinite(x) || !std::isfinite(y)) return item_fail("must be finite");
      if (const std::string broken = bound_violation(spec, std::abs(x) > std::abs(y) ? x : y); !broken.empty())
        return item_fail(broken + " (each coordinate)");
      points.push_back({x, y});
    }
  }
  if (spec.type() == ParamType::kDoubles) stored.value = std::move(numbers);
  else if (spec.type() == ParamType::kStrings) stored.value = std::move(strings);
  else stored.value = std::move(points);
  return true;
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

}  // namespace saferpath
