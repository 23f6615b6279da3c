#pragma once
// A node's private ROS parameters as configuration: each becomes a value in the config tree,
// located "ROS parameter /node/name", and is validated by the same schema as a file, so a bad
// parameter gets the same error (key, value, rule) as the same key written in YAML.

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "saferpath/config_node.h"
#include "saferpath/parameters.h"

namespace saferpath::ros1 {

// The private parameter `name` as a config node (strings, numbers, booleans, and lists of
// them); throws ConfigError for values a config cannot hold (a struct, binary data, a date).
ConfigNode ros_parameter_node(const ros::NodeHandle& private_nh, const std::string& name);

// `~set`: one "key.path=value" override, or a list of them, as on the command line.
std::vector<std::string> ros_overrides(const ros::NodeHandle& private_nh);

// Sets `prefix.KEY` of `tree` for every key of `schema` the node has as a private parameter.
void apply_ros_parameters(const ros::NodeHandle& private_nh, const ParameterSchema& schema, const std::string& prefix,
                          ConfigNode& tree);

// Throws ConfigError naming every private parameter of the node that is neither a key of one of
// `schemas` nor in `extra` (a misspelt ~image_topc would otherwise be ignored), with the nearest
// known name.
void refuse_unknown_ros_parameters(const ros::NodeHandle& private_nh, const std::vector<const ParameterSchema*>& schemas,
                                   const std::vector<std::string>& extra);

// A section made of private parameters alone (keys of `schema`, defaults for the rest),
// validated like a file's section named `section`. Throws ConfigError.
Parameters ros_parameters_section(const ros::NodeHandle& private_nh, const ParameterSchema& schema,
                                  const std::string& section);

}  // namespace saferpath::ros1
