#pragma once
// Parameters bound to the fields of a settings struct. One declaration gives a key its default,
// unit, bounds and description and names the field its value goes to (as OMPL's declareParam
// binds a name to a setter), so a plugin's settings have one default, the schema's, and no key
// is copied into a field by hand under another name:
//
//   struct GainSettings { double gain; int steps; std::optional<double> limit; };  // no defaults here
//   const BoundParameters<GainSettings>& gain_parameters() {
//     static const BoundParameters<GainSettings> b = [] {
//       BoundParameters<GainSettings> b;
//       b.bind("gain", &GainSettings::gain, 1.0, "Proportional gain").unit("1/s").at_least(0);
//       b.bind("steps", &GainSettings::steps, 10, "Iterations per call").range(1, 1000);
//       b.bind_optional("limit", &GainSettings::limit, "Output limit (none if absent)").unit("m/s");
//       return b;
//     }();
//     return b;
//   }
//   static ParameterSchema schema() { return gain_parameters().schema(); }   // or append() it
//   MyPlugin(const Parameters& p, ...) : settings_(gain_parameters().read(p)) {}
//
// Cross-field rules go in schema().add_check(), so `saferpath validate` checks them without
// constructing the plugin. Fields that come from several keys (a list into three numbers) or
// from the plugin's context (the robot) are filled with derive() or by the plugin after read().

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"
#include "saferpath/parameters.h"

namespace saferpath {

// `schema`'s block with no keys, validated: every parameter at its default. For schemas without
// plugin parameters (there is no registry to resolve them). Throws ConfigError when a parameter
// is required.
inline Parameters default_parameters(const ParameterSchema& schema) {
  return ParameterValidator(nullptr).validate_or_throw(ConfigNode::map({}), schema);
}

template <class Settings>
class BoundParameters {
 public:
  using Reader = std::function<void(const Parameters&, Settings&)>;

  ParameterSpec& bind(const std::string& name, double Settings::*field, double default_value, std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = p.get_double(name); });
    return schema_.add_double(name, default_value, std::move(description));
  }
  ParameterSpec& bind(const std::string& name, int Settings::*field, int default_value, std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = static_cast<int>(p.get_int(name)); });
    return schema_.add_int(name, default_value, std::move(description));
  }
  ParameterSpec& bind(const std::string& name, std::int64_t Settings::*field, std::int64_t default_value,
                      std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = p.get_int(name); });
    return schema_.add_int(name, default_value, std::move(description));
  }
  ParameterSpec& bind(const std::string& name, std::size_t Settings::*field, std::size_t default_value,
                      std::string description) {
    readers_.push_back(
        [name, field](const Parameters& p, Settings& s) { s.*field = static_cast<std::size_t>(p.get_int(name)); });
    return schema_.add_int(name, static_cast<std::int64_t>(default_value), std::move(description)).at_least(0);
  }
  ParameterSpec& bind(const std::string& name, bool Settings::*field, bool default_value, std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = p.get_bool(name); });
    return schema_.add_bool(name, default_value, std::move(description));
  }
  ParameterSpec& bind(const std::string& name, std::string Settings::*field, std::string default_value,
                      std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = p.get_string(name); });
    return schema_.add_string(name, std::move(default_value), std::move(description));
  }
  ParameterSpec& bind(const std::string& name, std::vector<double> Settings::*field, std::vector<double> default_value,
                      std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) { s.*field = p.get_doubles(name); });
    return schema_.add_doubles(name, std::move(default_value), std::move(description));
  }
  // An enum key whose choices map to values of the field's type (an enum class, usually).
  template <class E>
  ParameterSpec& bind_enum(const std::string& name, E Settings::*field, const std::string& default_choice,
                           std::vector<std::pair<std::string, E>> choices, std::string description) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    readers_.push_back([name, field, choices](const Parameters& p, Settings& s) {
      const std::string& chosen = p.get_enum(name);
      for (const auto& c : choices)
        if (c.first == chosen) s.*field = c.second;
    });
    return schema_.add_enum(name, default_choice, std::move(names), std::move(description));
  }
  // A number that may be left out: the field is empty then (no default to invent).
  ParameterSpec& bind_optional(const std::string& name, std::optional<double> Settings::*field, std::string description) {
    readers_.push_back([name, field](const Parameters& p, Settings& s) {
      s.*field = p.has(name) ? std::optional<double>(p.get_double(name)) : std::nullopt;
    });
    return schema_.add_optional(ParamType::kDouble, name, std::move(description));
  }
  // Fills fields that no single key holds, from the validated block (runs after the bound keys,
  // in the order added).
  void derive(Reader reader) { readers_.push_back(std::move(reader)); }
  // Takes over every key, check and reader of `other`, whose settings are the field `part` of
  // these (a group of parameters shared by several plugins). `other` must outlive this.
  template <class Part>
  void include(const BoundParameters<Part>& other, Part Settings::*part) {
    schema_.append(other.schema());
    readers_.push_back([&other, part](const Parameters& p, Settings& s) { other.read_into(p, s.*part); });
  }

  // A nested mapping `name` validated against `part_parameters`' schema, read into the field
  // `part` (absent: every default of the part). `part_parameters` must outlive this (a
  // function-local static, as above).
  template <class Part>
  ParameterSpec& bind_section(const std::string& name, const BoundParameters<Part>& part_parameters,
                              Part Settings::*part, std::string description) {
    readers_.push_back([name, &part_parameters, part](const Parameters& p, Settings& s) {
      part_parameters.read_into(p.get_section(name), s.*part);
    });
    return schema_.add_section(name, part_parameters.schema(), std::move(description));
  }

  ParameterSchema& schema() { return schema_; }
  const ParameterSchema& schema() const { return schema_; }

  // The settings of a block validated against schema() (or a schema that append()ed it): every
  // bound field from `parameters`, the others as in `base`.
  Settings read(const Parameters& parameters, Settings base = Settings{}) const {
    read_into(parameters, base);
    return base;
  }
  void read_into(const Parameters& parameters, Settings& settings) const {
    for (const Reader& r : readers_) r(parameters, settings);
  }
  // Every bound field at its schema default (a block with no keys).
  Settings defaults(Settings base = Settings{}) const {
    return read(default_parameters(schema_), std::move(base));
  }

 private:
  ParameterSchema schema_;
  std::vector<Reader> readers_;
};

}  // namespace saferpath
