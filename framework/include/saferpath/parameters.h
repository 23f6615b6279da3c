#pragma once
// Parameter schemas (what a plugin accepts) and validated parameter values (what it got).
// Plugins declare a schema; configuration is validated against it before anything runs;
// plugins then read values only through the typed accessors of Parameters.

#include <cstdint>
#include <limits>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "saferpath/config_error.h"
#include "saferpath/geometry.h"
#include "saferpath/interface_kind.h"

namespace saferpath {

enum class ParamType {
  kBool,
  kInt,
  kDouble,
  kString,
  kPath,     // a file or folder; relative values resolve against the file that set them
  kEnum,     // one string of a fixed set
  kDoubles,  // list of numbers
  kStrings,  // list of strings
  kPoints,   // list of [x, y] pairs, metres
  kSection,  // a nested mapping with its own schema
  kSectionList,  // a list of mappings, each with the same schema (e.g. a world's obstacles)
  kSectionMap,   // a mapping from names to mappings with the same schema (e.g. experiment methods)
  kPlugin,   // a nested plugin block {plugin: NAME, ...its parameters} of one interface
};

// "bool", "int", "double", ... as shown in docs and messages.
const char* to_string(ParamType type);

class ConfigNode;
class ParameterSchema;
class Parameters;
struct PluginBlock;
ConfigNode to_config_node(const Parameters& parameters);

// Numbers (int, double, lists of numbers, points) with no declared bound on a side are held to
// this magnitude on that side: a size, extent or coefficient far beyond it only exhausts memory
// or trips a library's assertion. Declare a wider bound (e.g. a seed's) where one is meant.
inline constexpr double kDefaultParameterMagnitude = 1e6;

// One declared parameter. Built fluently: schema.add_double("gain", 1.0, "...").unit("1/s").at_least(0);
class ParameterSpec {
 public:
  using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string,
                             std::vector<double>, std::vector<std::string>, std::vector<Point2>>;

  ParameterSpec(std::string name, ParamType type, std::string description);

  ParameterSpec& unit(std::string unit);
  ParameterSpec& at_least(double bound);      // value >= bound (numbers; elementwise for lists)
  ParameterSpec& greater_than(double bound);  // value >  bound
  ParameterSpec& at_most(double bound);       // value <= bound
  ParameterSpec& less_than(double bound);     // value <  bound
  ParameterSpec& range(double lo, double hi) { return at_least(lo).at_most(hi); }
  ParameterSpec& length(std::size_t min_items, std::size_t max_items);  // lists
  ParameterSpec& required();                 // no default: must be given
  ParameterSpec& optional();                 // no default: may be absent (check has())
  ParameterSpec& default_value(Value value);

  const std::string& name() const { return name_; }
  ParamType type() const { return type_; }
  const std::string& description() const { return description_; }
  const std::string& unit_text() const { return unit_; }
  const Value& default_val() const { return default_; }
  // True when the parameter takes a value when left out of the configuration.
  bool has_default() const;
  bool is_required() const { return required_; }
  // optional() was called: an absent value (a section too) is left out, not defaulted.
  bool is_optional() const { return optional_; }
  // The declared bounds (none when not declared).
  std::optional<double> lower() const { return lower_; }
  std::optional<double> upper() const { return upper_; }
  // The bounds validation applies to a number: the declared ones, else -/+
  // kDefaultParameterMagnitude (inclusive) for numeric types; -/+inf for the others.
  double checked_lower() const;
  double checked_upper() const;
  bool lower_exclusive() const { return lower_exclusive_; }
  bool upper_exclusive() const { return upper_exclusive_; }
  std::size_t min_length() const { return min_length_; }
  std::size_t max_length() const { return max_length_; }
  const std::vector<std::string>& choices() const { return choices_; }
  const ParameterSchema* section() const { return section_.get(); }
  InterfaceKind plugin_interface() const { return plugin_interface_; }
  const std::string& default_plugin() const { return default_plugin_; }

  // "[0, 1e+06]", "(0, 1]", "one of: a, b", "2..8 items" — empty when unconstrained.
  std::string constraint_text() const;
  // The numeric bounds validation applies, "[0, 1e+06]"; "" for types without bounds.
  std::string bounds_text() const;
  // The list length rule alone, "3 items", ">= 1 items", "2..8 items"; "" when any length.
  std::string length_text() const;
  // The default as YAML text ("" when none).
  std::string default_text() const;

 private:
  friend class ParameterSchema;
  std::string name_;
  ParamType type_;
  std::string description_;
  std::string unit_;
  Value default_;
  bool required_ = false;
  std::optional<double> lower_, upper_;
  bool optional_ = false;
  bool lower_exclusive_ = false, upper_exclusive_ = false;
  std::size_t min_length_ = 0, max_length_ = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> choices_;
  std::shared_ptr<const ParameterSchema> section_;
  InterfaceKind plugin_interface_ = InterfaceKind::kGuidance;
  std::string default_plugin_;
};

// The ordered list of parameters a plugin (or a config section) accepts.
class ParameterSchema {
 public:
  ParameterSpec& add_bool(const std::string& name, bool default_value, std::string description);
  ParameterSpec& add_int(const std::string& name, std::int64_t default_value, std::string description);
  ParameterSpec& add_double(const std::string& name, double default_value, std::string description);
  ParameterSpec& add_string(const std::string& name, std::string default_value, std::string description);
  ParameterSpec& add_path(const std::string& name, std::string default_value, std::string description);
  ParameterSpec& add_enum(const std::string& name, std::string default_value,
                          std::vector<std::string> choices, std::string description);
  ParameterSpec& add_doubles(const std::string& name, std::vector<double> default_value, std::string description);
  ParameterSpec& add_strings(const std::string& name, std::vector<std::string> default_value, std::string description);
  ParameterSpec& add_points(const std::string& name, std::vector<Point2> default_value, std::string description);
  // A parameter without a default that may be left out (Parameters::has() says whether it was
  // given): numbers, strings, paths and lists; not enums, sections or plugins.
  ParameterSpec& add_optional(ParamType type, const std::string& name, std::string description);
  // A nested mapping validated against `schema`; absent means all of its defaults.
  ParameterSpec& add_section(const std::string& name, ParameterSchema schema, std::string description);
  // A list of mappings validated against `schema`; absent means an empty list.
  ParameterSpec& add_section_list(const std::string& name, ParameterSchema schema, std::string description);
  // A mapping NAME -> mapping, each validated against `schema`, in file order; absent = empty.
  ParameterSpec& add_section_map(const std::string& name, ParameterSchema schema, std::string description);
  // A nested plugin of interface `kind`; `default_plugin` "" makes it required.
  ParameterSpec& add_plugin(const std::string& name, InterfaceKind kind, std::string default_plugin,
                            std::string description);

  // A rule across parameters (e.g. "scale_min < scale_max") that `saferpath validate` checks
  // without constructing the plugin: `check` gets the block's validated values and reports a
  // broken rule with Parameters::fail (any other exception is a bug in the check). Checks run in
  // the order added, only on a block whose every value validated, and each may report one
  // problem. Constructors need not repeat them.
  void add_check(std::function<void(const Parameters&)> check);

  // A key this schema no longer takes because it became `new_name` (a parameter of this
  // schema): a file that still says `old_name` gets "renamed: use 'new_name'" instead of an
  // unknown-key error.
  void add_renamed(const std::string& old_name, const std::string& new_name);

  // Adds every parameter, check and renamed key of `other` (a group of parameters that several
  // schemas share). Throws std::logic_error when a name is already declared.
  void append(const ParameterSchema& other);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const std::vector<std::pair<std::string, std::string>>& renamed() const { return renamed_; }
  const std::vector<std::function<void(const Parameters&)>>& checks() const { return checks_; }
  const ParameterSpec* find(const std::string& name) const;
  bool empty() const { return specs_.empty(); }

 private:
  ParameterSpec& add(ParameterSpec spec);
  std::vector<ParameterSpec> specs_;
  std::vector<std::function<void(const Parameters&)>> checks_;
  std::vector<std::pair<std::string, std::string>> renamed_;  // (old name, new name)
};

// The validated, typed values of one schema (defaults filled in). Immutable, cheap to copy.
// Accessors throw std::logic_error when `name` is not in the schema or has another type —
// that is a programming error in the plugin, not a configuration error.
class Parameters {
 public:
  Parameters();

  const std::string& key_path() const;       // e.g. "pipeline.refiner"
  const SourceLocation& location() const;    // where the block itself was written
  const ParameterSchema& schema() const;

  // True when the value exists (given, or defaulted). False only for optional() parameters
  // left out.
  bool has(const std::string& name) const;
  // True when the value was written in configuration (not defaulted).
  bool is_set(const std::string& name) const;
  // Where the value was written; the block's location for defaults.
  SourceLocation location_of(const std::string& name) const;

  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  // Absolute (or as given, if already absolute) path; "" stays "".
  const std::string& get_path(const std::string& name) const;
  const std::string& get_enum(const std::string& name) const;
  const std::vector<double>& get_doubles(const std::string& name) const;
  const std::vector<std::string>& get_strings(const std::string& name) const;
  const std::vector<Point2>& get_points(const std::string& name) const;
  const Parameters& get_section(const std::string& name) const;
  const std::vector<Parameters>& get_section_list(const std::string& name) const;
  const std::vector<std::pair<std::string, Parameters>>& get_section_map(const std::string& name) const;
  const PluginBlock& get_plugin(const std::string& name) const;

  // Throws ConfigError for parameter `name` (its location, key path and value) breaking `rule`.
  // For checks a schema cannot express (e.g. "must be less than max_v").
  [[noreturn]] void fail(const std::string& name, const std::string& rule) const;

  // Every value as text for messages and dumps (lists as YAML flow sequences).
  std::string value_text(const std::string& name) const;

 private:
  friend class ParameterValidator;
  friend ConfigNode to_config_node(const Parameters& parameters);
  struct StoredValue;
  struct Data;
  explicit Parameters(std::shared_ptr<const Data> data);
  const StoredValue* find_stored(const std::string& name) const;
  const StoredValue& stored(const std::string& name, ParamType expected) const;
  std::shared_ptr<const Data> data_;
};

// A nested plugin selection: which plugin, and its validated parameters.
struct PluginBlock {
  InterfaceKind kind = InterfaceKind::kGuidance;
  std::string plugin;     // plugin name
  Parameters parameters;  // validated against that plugin's schema
  SourceLocation location;
};

}  // namespace saferpath
