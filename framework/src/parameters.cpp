#include "saferpath/parameters.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "parameters_internal.h"
#include "saferpath/config_node.h"

namespace saferpath {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kString: return "string";
    case ParamType::kPath: return "path";
    case ParamType::kEnum: return "enum";
    case ParamType::kDoubles: return "list of doubles";
    case ParamType::kStrings: return "list of strings";
    case ParamType::kPoints: return "list of [x, y]";
    case ParamType::kSection: return "section";
    case ParamType::kSectionList: return "list of sections";
    case ParamType::kSectionMap: return "map of sections";
    case ParamType::kPlugin: return "plugin";
  }
  return "?";
}

std::string format_double(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) return ".nan";
  char buffer[32];
  if (value == std::trunc(value) && std::abs(value) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.1f", value);
    return buffer;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::string text = buffer;
  // Keep it a YAML float, not an int, so a dump re-reads with the same type.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

// ---------------------------------------------------------------- ParameterSpec

ParameterSpec::ParameterSpec(std::string name, ParamType type, std::string description)
    : name_(std::move(name)), type_(type), description_(std::move(description)) {}

ParameterSpec& ParameterSpec::unit(std::string unit) {
  unit_ = std::move(unit);
  return *this;
}
ParameterSpec& ParameterSpec::at_least(double bound) {
  lower_ = bound;
  lower_exclusive_ = false;
  return *this;
}
ParameterSpec& ParameterSpec::greater_than(double bound) {
  lower_ = bound;
  lower_exclusive_ = true;
  return *this;
}
ParameterSpec& ParameterSpec::at_most(double bound) {
  upper_ = bound;
  upper_exclusive_ = false;
  return *this;
}
ParameterSpec& ParameterSpec::less_than(double bound) {
  upper_ = bound;
  upper_exclusive_ = true;
  return *this;
}
ParameterSpec& ParameterSpec::length(std::size_t min_items, std::size_t max_items) {
  min_length_ = min_items;
  max_length_ = max_items;
  return *this;
}
ParameterSpec& ParameterSpec::required() {
  required_ = true;
  default_ = std::monostate{};
  default_plugin_.clear();
  return *this;
}
ParameterSpec& ParameterSpec::optional() {
  required_ = false;
  optional_ = true;
  default_ = std::monostate{};
  return *this;
}
ParameterSpec& ParameterSpec::default_value(Value value) {
  default_ = std::move(value);
  required_ = false;
  return *this;
}

bool ParameterSpec::has_default() const {
  if (required_) return false;
  if (type_ == ParamType::kSection || type_ == ParamType::kSectionList || type_ == ParamType::kSectionMap) return true;
  if (type_ == ParamType::kPlugin) return !default_plugin_.empty();
  return !std::holds_alternative<std::monostate>(default_);
}

namespace {

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string t = format_double(v);
  if (t.size() > 2 && t.compare(t.size() - 2, 2, ".0") == 0) t.resize(t.size() - 2);
  return t;
}

std::string quote_if_needed(const std::string& s) {
  if (s.empty()) return "\"\"";
  return s;
}

}  // namespace

namespace {

bool is_numeric(ParamType t) {
  return t == ParamType::kInt || t == ParamType::kDouble || t == ParamType::kDoubles || t == ParamType::kPoints;
}

}  // namespace

double ParameterSpec::checked_lower() const {
  if (lower_) return *lower_;
  return is_numeric(type_) ? -kDefaultParameterMagnitude : -std::numeric_limits<double>::infinity();
}

double ParameterSpec::checked_upper() const {
  if (upper_) return *upper_;
  return is_numeric(type_) ? kDefaultParameterMagnitude : std::numeric_limits<double>::infinity();
}

std::string ParameterSpec::bounds_text() const {
  if (!is_numeric(type_)) return "";
  std::string out = (lower_ && lower_exclusive_ ? "(" : "[") + number_text(checked_lower());
  out += ", ";
  out += number_text(checked_upper()) + (upper_ && upper_exclusive_ ? ")" : "]");
  return out;
}

std::string ParameterSpec::length_text() const {
  const bool is_list = type_ == ParamType::kDoubles || type_ == ParamType::kStrings || type_ == ParamType::kPoints;
  constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();
  if (!is_list || (min_length_ == 0 && max_length_ == kAny)) return "";
  if (min_length_ == max_length_) return std::to_string(min_length_) + (min_length_ == 1 ? " item" : " items");
  if (max_length_ == kAny) return ">= " + std::to_string(min_length_) + " items";
  return std::to_string(min_length_) + ".." + std::to_string(max_length_) + " items";
}

std::string ParameterSpec::constraint_text() const {
  if (type_ == ParamType::kPlugin) return std::string("a ") + to_string(plugin_interface_) + " plugin";
  if (!choices_.empty()) {
    std::string out = "one of: ";
    for (std::size_t i = 0; i < choices_.size(); ++i) out += (i ? ", " : "") + choices_[i];
    return out;
  }
  const std::string bounds = bounds_text(), length = length_text();
  if (!bounds.empty() && !length.empty()) return bounds + "; " + length;
  return bounds.empty() ? length : bounds;
}

std::string ParameterSpec::default_text() const {
  if (type_ == ParamType::kSection || type_ == ParamType::kSectionList || type_ == ParamType::kSectionMap) return "";
  if (type_ == ParamType::kPlugin) return default_plugin_;
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return quote_if_needed(s); }
    std::string operator()(const std::vector<double>& v) const {
      std::string o = "[";
      for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + format_double(v[i]);
      return o + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string o = "[";
      for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + quote_if_needed(v[i]);
      return o + "]";
    }
    std::string operator()(const std::vector<Point2>& v) const {
      std::string o = "[";
      for (std::size_t i = 0; i < v.size(); ++i)
        o += (i ? ", [" : "[") + format_double(v[i].x) + ", " + format_double(v[i].y) + "]";
      return o + "]";
    }
  };
  return std::visit(Visitor{}, default_);
}

// ---------------------------------------------------------------- ParameterSchema

ParameterSpec& ParameterSchema::add(ParameterSpec spec) {
  if (find(spec.name()) != nullptr)
    throw std::logic_error("parameter '" + spec.name() + "' declared twice in one schema");
  if (spec.name().empty() || spec.name() == "plugin" || spec.name() == "extends")
    throw std::logic_error("parameter name '" + spec.name() + "' is reserved");
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParameterSpec& ParameterSchema::add_bool(const std::string& name, bool v, std::string d) {
  return add(ParameterSpec(name, ParamType::kBool, std::move(d))).default_value(v);
}
void ParameterSchema::add_check(std::function<void(const Parameters&)> check) {
  if (!check) throw std::logic_error("ParameterSchema::add_check: empty check");
  checks_.push_back(std::move(check));
}

ParameterSpec& ParameterSchema::add_optional(ParamType type, const std::string& name, std::string description) {
  if (type == ParamType::kEnum || type == ParamType::kSection || type == ParamType::kSectionList ||
      type == ParamType::kSectionMap || type == ParamType::kPlugin)
    throw std::logic_error("ParameterSchema::add_optional: '" + name + "' must be a number, string, path or list");
  return add(ParameterSpec(name, type, std::move(description))).optional();
}

void ParameterSchema::append(const ParameterSchema& other) {
  for (const ParameterSpec& spec : other.specs_) add(spec);
  for (const auto& check : other.checks_) checks_.push_back(check);
  for (const auto& [old_name, new_name] : other.renamed_) renamed_.emplace_back(old_name, new_name);
}

void ParameterSchema::add_renamed(const std::string& old_name, const std::string& new_name) {
  if (find(new_name) == nullptr || find(old_name) != nullptr)
    throw std::logic_error("ParameterSchema::add_renamed: '" + new_name + "' must be a parameter and '" + old_name +
                           "' must not");
  renamed_.emplace_back(old_name, new_name);
}

ParameterSpec& ParameterSchema::add_int(const std::string& name, std::int64_t v, std::string d) {
  return add(ParameterSpec(name, ParamType::kInt, std::move(d))).default_value(v);
}
ParameterSpec& ParameterSchema::add_double(const std::string& name, double v, std::string d) {
  return add(ParameterSpec(name, ParamType::kDouble, std::move(d))).default_value(v);
}
ParameterSpec& ParameterSchema::add_string(const std::string& name, std::string v, std::string d) {
  return add(ParameterSpec(name, ParamType::kString, std::move(d))).default_value(std::move(v));
}
ParameterSpec& ParameterSchema::add_path(const std::string& name, std::string v, std::string d) {
  return add(ParameterSpec(name, ParamType::kPath, std::move(d))).default_value(std::move(v));
}
ParameterSpec& ParameterSchema::add_enum(const std::string& name, std::string v,
                                         std::vector<std::string> choices, std::string d) {
  bool known = false;
  for (const std::string& c : choices) known = known || c == v;
  if (!known) throw std::logic_error("default of enum '" + name + "' is not one of its choices");
  ParameterSpec& spec = add(ParameterSpec(name, ParamType::kEnum, std::move(d))).default_value(std::move(v));
  spec.choices_ = std::move(choices);
  return spec;
}
ParameterSpec& ParameterSchema::add_doubles(const std::string& name, std::vector<double> v, std::string d) {
  return add(ParameterSpec(name, ParamType::kDoubles, std::move(d))).default_value(std::move(v));
}
ParameterSpec& ParameterSchema::add_strings(const std::string& name, std::vector<std::string> v, std::string d) {
  return add(ParameterSpec(name, ParamType::kStrings, std::move(d))).default_value(std::move(v));
}
ParameterSpec& ParameterSchema::add_points(const std::string& name, std::vector<Point2> v, std::string d) {
  return add(ParameterSpec(name, ParamType::kPoints, std::move(d))).default_value(std::move(v));
}
ParameterSpec& ParameterSchema::add_section(const std::string& name, ParameterSchema schema, std::string d) {
  ParameterSpec& spec = add(ParameterSpec(name, ParamType::kSection, std::move(d)));
  spec.section_ = std::make_shared<const ParameterSchema>(std::move(schema));
  return spec;
}
ParameterSpec& ParameterSchema::add_section_list(const std::string& name, ParameterSchema schema, std::string d) {
  ParameterSpec& spec = add(ParameterSpec(name, ParamType::kSectionList, std::move(d)));
  spec.section_ = std::make_shared<const ParameterSchema>(std::move(schema));
  return spec;
}
ParameterSpec& ParameterSchema::add_section_map(const std::string& name, ParameterSchema schema, std::string d) {
  ParameterSpec& spec = add(ParameterSpec(name, ParamType::kSectionMap, std::move(d)));
  spec.section_ = std::make_shared<const ParameterSchema>(std::move(schema));
  return spec;
}
ParameterSpec& ParameterSchema::add_plugin(const std::string& name, InterfaceKind kind,
                                           std::string default_plugin, std::string d) {
  ParameterSpec& spec = add(ParameterSpec(name, ParamType::kPlugin, std::move(d)));
  spec.plugin_interface_ = kind;
  spec.default_plugin_ = std::move(default_plugin);
  spec.required_ = spec.default_plugin_.empty();
  return spec;
}

const ParameterSpec* ParameterSchema::find(const std::string& name) const {
  for (const ParameterSpec& s : specs_)
    if (s.name() == name) return &s;
  return nullptr;
}

// ---------------------------------------------------------------- Parameters

Parameters::Parameters() : data_(std::make_shared<const Data>()) {}
Parameters::Parameters(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

const std::string& Parameters::key_path() const { return data_->key_path; }
const SourceLocation& Parameters::location() const { return data_->location; }
const ParameterSchema& Parameters::schema() const { return data_->schema; }

const Parameters::StoredValue* Parameters::find_stored(const std::string& name) const {
  const auto it = data_->values.find(name);
  return it == data_->values.end() ? nullptr : &it->second;
}

const Parameters::StoredValue& Parameters::stored(const std::string& name, ParamType expected) const {
  const ParameterSpec* spec = data_->schema.find(name);
  if (spec == nullptr)
    throw std::logic_error("parameter '" + name + "' is not declared in the schema of '" + data_->key_path + "'");
  if (spec->type() != expected)
    throw std::logic_error("parameter '" + data_->key_path + "." + name + "' is a " + to_string(spec->type()) +
                           ", read as " + to_string(expected));
  const StoredValue* v = find_stored(name);
  if (v == nullptr || !v->present)
    throw std::logic_error("optional parameter '" + data_->key_path + "." + name +
                           "' is absent: check has() first");
  return *v;
}

bool Parameters::has(const std::string& name) const {
  const StoredValue* v = find_stored(name);
  return v != nullptr && v->present;
}

bool Parameters::is_set(const std::string& name) const {
  const StoredValue* v = find_stored(name);
  return v != nullptr && v->given;
}

SourceLocation Parameters::location_of(const std::string& name) const {
  const StoredValue* v = find_stored(name);
  return v != nullptr && v->given ? v->location : data_->location;
}

bool Parameters::get_bool(const std::string& n) const { return std::get<bool>(stored(n, ParamType::kBool).value); }
std::int64_t Parameters::get_int(const std::string& n) const {
  return std::get<std::int64_t>(stored(n, ParamType::kInt).value);
}
double Parameters::get_double(const std::string& n) const { return std::get<double>(stored(n, ParamType::kDouble).value); }
const std::string& Parameters::get_string(const std::string& n) const {
  return std::get<std::string>(stored(n, ParamType::kString).value);
}
const std::string& Parameters::get_path(const std::string& n) const {
  return std::get<std::string>(stored(n, ParamType::kPath).value);
}
const std::string& Parameters::get_enum(const std::string& n) const {
  return std::get<std::string>(stored(n, ParamType::kEnum).value);
}
const std::vector<double>& Parameters::get_doubles(const std::string& n) const {
  return std::get<std::vector<double>>(stored(n, ParamType::kDoubles).value);
}
const std::vector<std::string>& Parameters::get_strings(const std::string& n) const {
  return std::get<std::vector<std::string>>(stored(n, ParamType::kStrings).value);
}
const std::vector<Point2>& Parameters::get_points(const std::string& n) const {
  return std::get<std::vector<Point2>>(stored(n, ParamType::kPoints).value);
}
const Parameters& Parameters::get_section(const std::string& n) const {
  return std::get<Parameters>(stored(n, ParamType::kSection).value);
}
const std::vector<Parameters>& Parameters::get_section_list(const std::string& n) const {
  return std::get<std::vector<Parameters>>(stored(n, ParamType::kSectionList).value);
}
const std::vector<std::pair<std::string, Parameters>>& Parameters::get_section_map(const std::string& n) const {
  return std::get<std::vector<std::pair<std::string, Parameters>>>(stored(n, ParamType::kSectionMap).value);
}
const PluginBlock& Parameters::get_plugin(const std::string& n) const {
  return std::get<PluginBlock>(stored(n, ParamType::kPlugin).value);
}

void Parameters::fail(const std::string& name, const std::string& rule) const {
  const std::string path = data_->key_path.empty() ? name : data_->key_path + "." + name;
  throw ConfigError(ConfigDiagnostic{location_of(name), path, value_text(name), rule});
}

}  // namespace saferpath
