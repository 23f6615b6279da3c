// YAML parsing (yaml-cpp) into ConfigNode trees, `extends:` resolution and `--set` overrides.
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "saferpath/config_node.h"

namespace saferpath {
namespace fs = std::filesystem;
namespace {

constexpr const char* kExtendsKey = "extends";

SourceLocation location_of(const YAML::Mark& mark, const std::string& file) {
  // yaml-cpp marks are 0-based; ours are 1-based.
  return {file, mark.line + 1, mark.column + 1};
}

ConfigError error_at(const SourceLocation& where, const std::string& key, const std::string& value,
                     const std::string& rule) {
  return ConfigError(ConfigDiagnostic{where, key, value, rule});
}

// Converts a yaml-cpp tree. `fixed` replaces every location (for --set values).
ConfigNode convert(const YAML::Node& node, const std::string& file,
                   const std::optional<SourceLocation>& fixed) {
  const SourceLocation where = fixed ? *fixed : location_of(node.Mark(), file);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return ConfigNode::null(where);
    case YAML::NodeType::Scalar:
      // yaml-cpp tags quoted scalars "!" and plain ones "?".
      return ConfigNode::scalar(node.Scalar(), where, node.Tag() == "!");
    case YAML::NodeType::Sequence: {
      ConfigNode out = ConfigNode::sequence(where);
      for (const YAML::Node& item : node) out.items().push_back(convert(item, file, fixed));
      return out;
    }
    case YAML::NodeType::Map: {
      ConfigNode out = ConfigNode::map(where);
      for (auto it = node.begin(); it != node.end(); ++it) {
        const SourceLocation key_where = fixed ? *fixed : location_of(it->first.Mark(), file);
        if (!it->first.IsScalar())
          throw error_at(key_where, "", "", "mapping keys must be plain strings");
        const std::string key = it->first.Scalar();
        if (out.find(key) != nullptr)
          throw error_at(key_where, key, "", "duplicate key in the same mapping");
        out.entries().push_back({key, key_where, convert(it->second, file, fixed)});
      }
      return out;
    }
  }
  return ConfigNode::null(where);
}

ConfigNode parse(const std::string& text, const std::string& file) {
  try {
    const YAML::Node root = YAML::Load(text);
    ConfigNode node = convert(root, file, std::nullopt);
    if (node.is_null()) node = ConfigNode::map({file, 1, 1});  // an empty file is an empty map
    return node;
  } catch (const YAML::ParserException& e) {
    throw error_at(location_of(e.mark, file), "", "", "YAML syntax error: " + e.msg);
  }
}

class Resolver {
 public:
  ConfigNode load(const std::string& path, const SourceLocation* referrer) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
    const std::string id = ec ? path : canonical.string();
    if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
      std::string chain;
      for (const std::string& s : stack_) chain += s + " -> ";
      throw error_at(referrer ? *referrer : SourceLocation{path, 0, 0}, kExtendsKey, path,
                     "extends cycle: " + chain + id);
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      const std::string why = fs::exists(path) ? "file cannot be read" : "file not found";
      throw error_at(referrer ? *referrer : SourceLocation{path, 0, 0}, referrer ? kExtendsKey : "",
                     path, why);
    }
    // Before parsing: yaml-cpp takes about a minute and gigabytes for a 50 MB file.
    const std::uintmax_t size = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
    if (!ec && size > kMaxConfigFileBytes)
      throw error_at(referrer ? *referrer : SourceLocation{path, 0, 0}, referrer ? kExtendsKey : "", path,
                     "the file has " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(kMaxConfigFileBytes) + " a configuration file may have");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return load_text(buffer.str(), path, fs::path(path).parent_path().string(), id);
  }

  ConfigNode load_text(const std::string& text, const std::string& name, const std::string& dir,
                       const std::string& id) {
    ConfigNode node = parse(text, name);
    stack_.push_back(id);
    resolve(node, dir.empty() ? "." : dir);
    stack_.pop_back();
    return node;
  }

  // Resolves every `extends:` in `node`, relative paths against `dir`.
  void resolve(ConfigNode& node, const std::string& dir) {
    if (node.is_sequence()) {
      for (ConfigNode& item : node.items()) resolve(item, dir);
      return;
    }
    if (!node.is_map()) return;
    for (ConfigNode::Entry& e : node.entries())
      if (e.key != kExtendsKey) resolve(e.value, dir);
    resolve_here(node, dir);
  }

 private:
  void resolve_here(ConfigNode& node, const std::string& dir) {
    const ConfigNode* extends = node.find(kExtendsKey);
    if (extends == nullptr) return;

    std::vector<const ConfigNode*> targets;
    if (extends->is_scalar()) {
      targets.push_back(extends);
    } else if (extends->is_sequence()) {
      for (const ConfigNode& item : extends->items()) targets.push_back(&item);
    }
    if (targets.empty())
      throw error_at(extends->location(), kExtendsKey, extends->summary(),
                     "must be a file path or a non-empty list of file paths");
    ConfigNode base = ConfigNode::map(node.location());
    for (const ConfigNode* target : targets) {
      if (!target->is_scalar() || target->text().empty())
        throw error_at(target->location(), kExtendsKey, target->summary(), "must be a file path");
      static const std::string kShipped = "@saferpath/";
      fs::path p(target->text());
      if (target->text().compare(0, kShipped.size(), kShipped) == 0)
        p = fs::path(shipped_configs_dir()) / target->text().substr(kShipped.size());
      else if (p.is_relative())
        p = fs::path(dir) / p;
      ConfigNode loaded = load(p.lexically_normal().string(), &target->location());
      if (!loaded.is_map())
        throw error_at(target->location(), kExtendsKey, target->text(),
                       "the extended file's top level must be a mapping");
      base = merge_config(std::move(base), loaded);
    }
    ConfigNode own = node;
    own.erase(kExtendsKey);
    node = merge_config(std::move(base), own);
  }

  std::vector<std::string> stack_;
};

}  // namespace

ConfigNode ConfigLoader::load_file(const std::string& path) const { return Resolver().load(path, nullptr); }

ConfigNode ConfigLoader::load_string(const std::string& yaml, const std::string& name,
                                     const std::string& base_dir) const {
  return Resolver().load_text(yaml, name, base_dir, "<string>:" + name);
}

void ConfigLoader::apply_overrides(ConfigNode& root, const std::vector<std::string>& assignments) {
  for (const std::string& assignment : assignments) {
    const SourceLocation where{"--set " + assignment, 0, 0};
    const std::size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
      throw error_at(where, "", assignment, "an override must look like key.path=value");
    const std::string path = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    ConfigNode value;
    try {
      value = convert(YAML::Load(text), where.file, where);
    } catch (const YAML::ParserException& e) {
      throw error_at(where, path, text, "value is not valid YAML: " + e.msg);
    }
    // `extends:` in the value, as in any mapping; relative paths from the working directory.
    Resolver().resolve(value, fs::current_path().string());
    set_at_path(root, path, std::move(value), where);
  }
}

void ConfigLoader::set_at_path(ConfigNode& root, const std::string& path, ConfigNode value, const SourceLocation& where) {
  std::vector<std::string> keys;
  std::stringstream parts(path);
  for (std::string k; std::getline(parts, k, '.');) {
    if (k.empty()) throw error_at(where, path, value.summary(), "empty key in the key path");
    keys.push_back(k);
  }
  if (keys.empty()) throw error_at(where, path, value.summary(), "empty key path");
  if (!root.is_map()) root = ConfigNode::map(where);
  ConfigNode* node = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    ConfigNode* next = node->find(keys[i]);
    if (next == nullptr || next->is_null()) {
      if (value.is_null()) return;  // removing a key that is not there: nothing to do
      next = &node->set(keys[i], ConfigNode::map(where), where);
    }
    if (!next->is_map()) {
      // A plugin shorthand ("refiner: passthrough") becomes {plugin: passthrough}.
      if (next->is_scalar()) {
        ConfigNode expanded = ConfigNode::map(next->location());
        expanded.set("plugin", *next, next->location());
        *next = std::move(expanded);
      } else {
        throw error_at(where, walked, next->summary(),
                       "cannot set a key inside a " + std::string(next->is_sequence() ? "list" : "value"));
      }
    }
    node = next;
  }
  if (value.is_null()) {
    node->erase(keys.back());  // "k=null" (or "k=") removes the key: its default applies again
  } else {
    node->set(keys.back(), std::move(value), where);
  }
}

namespace {

void emit(YAML::Emitter& out, const ConfigNode& node) {
  switch (node.kind()) {
    case ConfigNode::Kind::kNull:
      out << YAML::Null;
      break;
    case ConfigNode::Kind::kScalar:
      if (node.quoted()) out << YAML::DoubleQuoted;
      out << node.text();
      break;
    case ConfigNode::Kind::kSequence: {
      const bool flat = std::all_of(node.items().begin(), node.items().end(),
                                    [](const ConfigNode& n) { return !n.is_map(); });
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const ConfigNode& item : node.items()) emit(out, item);
      out << YAML::EndSeq;
      break;
    }
    case ConfigNode::Kind::kMap:
      if (node.entries().empty()) out << YAML::Flow;
      out << YAML::BeginMap;
      for (const ConfigNode::Entry& e : node.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

std::string to_yaml(const ConfigNode& node) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, node);
  return std::string(out.c_str()) + "\n";
}

}  // namespace saferpath
