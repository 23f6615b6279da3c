#include "saferpath/ros/ros_parameters.h"

#include <algorithm>
#include <sstream>

#include <ros/param.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "saferpath/config_error.h"
#include "saferpath/config_validation.h"

namespace saferpath::ros1 {
namespace {

SourceLocation where(const ros::NodeHandle& nh, const std::string& name) {
  return {"ROS parameter " + nh.resolveName(name), 0, 0};
}

std::string number_text(double value) {
  std::ostringstream s;
  s.precision(17);
  s << value;
  return s.str();
}

ConfigNode to_node(XmlRpc::XmlRpcValue& value, const SourceLocation& at, const std::string& name) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeString:
      return ConfigNode::scalar(static_cast<std::string&>(value), at, true);
    case XmlRpc::XmlRpcValue::TypeInt:
      return ConfigNode::scalar(std::to_string(static_cast<int>(value)), at);
    case XmlRpc::XmlRpcValue::TypeDouble:
      return ConfigNode::scalar(number_text(static_cast<double>(value)), at);
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return ConfigNode::scalar(static_cast<bool>(value) ? "true" : "false", at);
    case XmlRpc::XmlRpcValue::TypeArray: {
      ConfigNode list = ConfigNode::sequence(at);
      for (int i = 0; i < value.size(); ++i) list.items().push_back(to_node(value[i], at, name));
      return list;
    }
    default:
      throw ConfigError(ConfigDiagnostic{at, name, value.toXml(),
                                         "a ROS parameter here must be a string, number, boolean or a list of them"});
  }
}

}  // namespace

ConfigNode ros_parameter_node(const ros::NodeHandle& private_nh, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  const SourceLocation at = where(private_nh, name);
  if (!private_nh.getParam(name, value)) return ConfigNode::null(at);
  return to_node(value, at, name);
}

std::vector<std::string> ros_overrides(const ros::NodeHandle& private_nh) {
  std::vector<std::string> out;
  if (!private_nh.hasParam("set")) return out;
  const ConfigNode node = ros_parameter_node(private_nh, "set");
  const auto take = [&](const ConfigNode& item) {
    if (!item.is_scalar())
      throw ConfigError(ConfigDiagnostic{where(private_nh, "set"), "set", item.summary(),
                                         "each override must be a string key.path=value"});
    out.push_back(item.text());
  };
  if (node.is_sequence()) {
    for (const ConfigNode& item : node.items()) take(item);
  } else {
    take(node);
  }
  return out;
}

void apply_ros_parameters(const ros::NodeHandle& private_nh, const ParameterSchema& schema, const std::string& prefix,
                          ConfigNode& tree) {
  for (const ParameterSpec& spec : schema.specs()) {
    if (!private_nh.hasParam(spec.name())) continue;
    const SourceLocation at = where(private_nh, spec.name());
    ConfigLoader::set_at_path(tree, prefix.empty() ? spec.name() : prefix + "." + spec.name(),
                              ros_parameter_node(private_nh, spec.name()), at);
  }
}

void refuse_unknown_ros_parameters(const ros::NodeHandle& private_nh, const std::vector<const ParameterSchema*>& schemas,
                                   const std::vector<std::string>& extra) {
  std::vector<std::string> known = extra;
  for (const ParameterSchema* schema : schemas)
    for (const ParameterSpec& spec : schema->specs()) known.push_back(spec.name());
  std::vector<std::string> all;
  if (!ros::param::getParamNames(all)) return;  // the master did not answer: the reads below will say so
  const std::string prefix = private_nh.getNamespace() + "/";
  DiagnosticList problems;
  for (const std::string& name : all) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string key = name.substr(prefix.size());
    if (key.empty() || key.find('/') != std::string::npos) continue;  // a nested namespace: not ours
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = nearest_name(key, known);
    problems.add({"ROS parameter " + name, 0, 0}, key, "",
                 "unknown parameter of this node" + (near.empty() ? std::string() : "; did you mean ~" + near + "?"));
  }
  problems.throw_if_any();
}

Parameters ros_parameters_section(const ros::NodeHandle& private_nh, const ParameterSchema& schema,
                                  const std::string& section) {
  const SourceLocation at{"ROS parameters of " + private_nh.getNamespace(), 0, 0};
  ConfigNode tree = ConfigNode::map(at);
  tree.set(section, ConfigNode::map(at), at);
  apply_ros_parameters(private_nh, schema, section, tree);
  ParameterSchema document;
  document.add_section(section, schema, "");
  return ParameterValidator(nullptr).validate_or_throw(tree, document).get_section(section);
}

}  // namespace saferpath::ros1
