#pragma once
// Storage of validated parameter values (private to the core library).

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "saferpath/parameters.h"

namespace saferpath {

struct Parameters::StoredValue {
  ParamType type = ParamType::kBool;
  std::variant<std::monostate, bool, std::int64_t, double, std::string, std::vector<double>,
               std::vector<std::string>, std::vector<Point2>, Parameters, PluginBlock, std::vector<Parameters>,
               std::vector<std::pair<std::string, Parameters>>>
      value;
  bool given = false;    // written in configuration (not a default)
  bool present = false;  // false only for optional parameters left out
  SourceLocation location;
};

struct Parameters::Data {
  std::string key_path;
  SourceLocation location;
  ParameterSchema schema;
  std::map<std::string, StoredValue> values;
};

// Shortest decimal text that reads back as exactly `value`.
std::string format_double(double value);

}  // namespace saferpath
