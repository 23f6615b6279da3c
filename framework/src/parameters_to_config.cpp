// The serialiser: validated Parameters back to a configuration tree, every default filled in
// (what `saferpath config dump` prints and every results folder keeps).
#include <cstdint>
#include <string>

#include "config_scalars.h"
#include "parameters_internal.h"
#include "saferpath/config_validation.h"

namespace saferpath {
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
