#pragma once
// A parsed YAML document that remembers, for every node, the file, line and column it came
// from — also after `extends:` merging and `--set` overrides, which plain yaml-cpp nodes
// cannot do.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "saferpath/config_error.h"

namespace saferpath {

class ConfigNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry;

  ConfigNode() = default;
  static ConfigNode null(SourceLocation where);
  static ConfigNode scalar(std::string text, SourceLocation where, bool quoted = false);
  static ConfigNode sequence(SourceLocation where);
  static ConfigNode map(SourceLocation where);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::kNull; }
  bool is_scalar() const { return kind_ == Kind::kScalar; }
  bool is_sequence() const { return kind_ == Kind::kSequence; }
  bool is_map() const { return kind_ == Kind::kMap; }
  const SourceLocation& location() const { return location_; }

  // Scalar text as written (without quotes); "" for other kinds.
  const std::string& text() const { return text_; }
  // True for a quoted scalar ('1' or "1"): such a scalar is always a string.
  bool quoted() const { return quoted_; }

  // Sequence items (empty for other kinds).
  const std::vector<ConfigNode>& items() const { return items_; }
  std::vector<ConfigNode>& items() { return items_; }

  // Map entries in file order (empty for other kinds).
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }

  // Map look-up; nullptr when absent or not a map.
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  // Inserts or replaces `key` (keeps position when replacing). Requires a map.
  ConfigNode& set(const std::string& key, ConfigNode value, SourceLocation key_location);
  // Removes `key` if present.
  void erase(const std::string& key);

  // A short rendering of the value for messages: the scalar text, "{...}", "[...]" or "null".
  std::string summary() const;

 private:
  Kind kind_ = Kind::kNull;
  SourceLocation location_;
  std::string text_;
  bool quoted_ = false;
  std::vector<ConfigNode> items_;
  std::vector<Entry> entries_;
};

struct ConfigNode::Entry {
  std::string key;
  SourceLocation key_location;
  ConfigNode value;
};

// The largest configuration file ConfigLoader reads (1 MiB; the shipped files are a few KB):
// larger ones are refused before parsing.
inline constexpr std::uintmax_t kMaxConfigFileBytes = 1u << 20;

// The folder of the configuration files shipped with this core library: the installed
// <prefix>/share/saferpath/configs beside it, or, for a build tree, the source tree's configs/.
// `extends: "@saferpath/robots/turtlebot3.yaml"` names a file in it from anywhere.
std::string shipped_configs_dir();

// Loads configuration files: YAML parsing, `extends:`, and `--set` overrides.
//
// `extends:` may appear in any mapping, as one path or a list of paths, relative to the file
// it is written in. The files are loaded (recursively resolved), deep-merged in order (later
// wins; maps merge key by key, lists and scalars replace), and the mapping's own keys are
// merged on top. A file that extends itself through any chain is an error naming the chain.
class ConfigLoader {
 public:
  // Parses and resolves `path`. Throws ConfigError (file:line:column) on unreadable files,
  // YAML syntax errors, bad `extends:` values and cycles.
  ConfigNode load_file(const std::string& path) const;

  // Parses YAML text as if it were the file `name` (for tests and embedded configs).
  // Relative `extends:` paths resolve against `base_dir`.
  ConfigNode load_string(const std::string& yaml, const std::string& name,
                         const std::string& base_dir = ".") const;

  // Applies "a.b.c=value" overrides in order. The value is parsed as YAML (so `--set
  // x=[1, 2]` gives a list). Missing intermediate maps are created; descending into a
  // non-map is an error. A null value (`k=null`, `k=~`, `k=`) removes the key, so its default
  // applies again (or, for an experiment's `methods.NAME`, the method is dropped). Types and
  // key names are checked later, by validation.
  static void apply_overrides(ConfigNode& root, const std::vector<std::string>& assignments);

  // Sets the dotted `path` ("a.b.c") of `root` to `value`, as one override does: missing maps
  // are created (with location `where`), a plugin shorthand scalar becomes {plugin: ...}, a
  // null `value` removes the key. Throws ConfigError at `where` for an empty key or a path
  // through a list or value.
  static void set_at_path(ConfigNode& root, const std::string& path, ConfigNode value, const SourceLocation& where);
};

// Deep merge: `overlay` onto `base` (maps merge recursively, everything else replaces). Two
// maps whose `plugin:` scalars differ do not merge: the overlay replaces the base (a stage
// switched to another plugin keeps none of the old plugin's parameters). A null overlay value
// removes the key from the result.
ConfigNode merge_config(ConfigNode base, const ConfigNode& overlay);

// Writes a node tree as YAML text (block style, keys in order).
std::string to_yaml(const ConfigNode& node);

}  // namespace saferpath
