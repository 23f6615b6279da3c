#pragma once
// How a YAML scalar reads as a number, an integer or a boolean: shared by the validator (what a
// value means) and the serialiser (whether a string must be quoted to stay a string).

#include <cstdint>

#include "saferpath/config_node.h"

namespace saferpath {

// A plain (unquoted) decimal number, or YAML's .inf/-.inf/.nan spellings. False for anything
// else (hex floats, "inf", quoted text, out of double range).
bool parse_number(const ConfigNode& node, double& out);

// A plain decimal integer in the range of int64.
bool parse_integer(const ConfigNode& node, std::int64_t& out);

// A plain YAML boolean (true/false, yes/no, on/off in yaml-cpp's spellings).
bool parse_bool(const ConfigNode& node, bool& out);

}  // namespace saferpath
