#include "saferpath/config_node.h"

#include <algorithm>

namespace saferpath {

ConfigNode ConfigNode::null(SourceLocation where) {
  ConfigNode n;
  n.location_ = std::move(where);
  return n;
}

ConfigNode ConfigNode::scalar(std::string text, SourceLocation where, bool quoted) {
  ConfigNode n;
  n.kind_ = Kind::kScalar;
  n.text_ = std::move(text);
  n.quoted_ = quoted;
  n.location_ = std::move(where);
  return n;
}

ConfigNode ConfigNode::sequence(SourceLocation where) {
  ConfigNode n;
  n.kind_ = Kind::kSequence;
  n.location_ = std::move(where);
  return n;
}

ConfigNode ConfigNode::map(SourceLocation where) {
  ConfigNode n;
  n.kind_ = Kind::kMap;
  n.location_ = std::move(where);
  return n;
}

const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}

ConfigNode* ConfigNode::find(const std::string& key) {
  for (Entry& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}

ConfigNode& ConfigNode::set(const std::string& key, ConfigNode value, SourceLocation key_location) {
  for (Entry& e : entries_) {
    if (e.key == key) {
      e.value = std::move(value);
      e.key_location = std::move(key_location);
      return e.value;
    }
  }
  entries_.push_back(Entry{key, std::move(key_location), std::move(value)});
  return entries_.back().value;
}

void ConfigNode::erase(const std::string& key) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.key == key; }),
                 entries_.end());
}

std::string ConfigNode::summary() const {
  switch (kind_) {
    case Kind::kNull: return "null";
    case Kind::kScalar: return text_;
    case Kind::kSequence: {
      std::string out = "[";
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ", ";
        if (out.size() > 60) return out + "...]";
        out += items_[i].summary();
      }
      return out + "]";
    }
    case Kind::kMap: return "{...}";
  }
  return "";
}

ConfigNode merge_config(ConfigNode base, const ConfigNode& overlay) {
  if (!base.is_map() || !overlay.is_map()) return overlay;
  // A plugin section that names another plugin replaces the base section: the base's
  // parameters belong to a different plugin.
  const ConfigNode* base_plugin = base.find("plugin");
  const ConfigNode* overlay_plugin = overlay.find("plugin");
  if (base_plugin && overlay_plugin && base_plugin->is_scalar() && overlay_plugin->is_scalar() &&
      base_plugin->text() != overlay_plugin->text())
    return overlay;
  for (const ConfigNode::Entry& e : overlay.entries()) {
    ConfigNode* existing = base.find(e.key);
    if (e.value.is_null()) {  // a null value removes the key (as `--set key=null` does)
      base.erase(e.key);
    } else if (existing != nullptr && existing->is_map() && e.value.is_map()) {
      ConfigNode merged = merge_config(*existing, e.value);
      base.set(e.key, std::move(merged), e.key_location);
    } else {
      base.set(e.key, e.value, e.key_location);
    }
  }
  // The merged map is "written" where the overlay is.
  ConfigNode result = ConfigNode::map(overlay.location());
  result.entries() = std::move(base.entries());
  return result;
}

}  // namespace saferpath
