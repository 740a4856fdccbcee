#include "aras/runtime/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "aras/runtime/files.hpp"
#include "aras/runtime/numbers.hpp"

namespace aras::runtime {
namespace {

// YAML parsers keep the first of two equal keys and drop the second without a word: the value a
// user edited may be the one ignored.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& path,
                           const std::string& origin) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      refuse_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", origin);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> lines;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string where = path.empty() ? key : path + "." + key;
    const int line = entry.first.Mark().line + 1;
    if (const auto [first, fresh] = lines.emplace(key, line); !fresh) {
      throw ConfigError(origin + ":" + std::to_string(line) + ": " + where +
                        ": given twice (first on line " + std::to_string(first->second) + ")");
    }
    refuse_duplicate_keys(entry.second, where, origin);
  }
}

std::string format_range(double min, double max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<Shared> shared, YAML::Node node, std::string path)
    : shared_(std::move(shared)), node_(std::move(node)), path_(std::move(path)) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  // An empty file is a configuration of defaults.
  std::string text, error;
  if (!read_user_file(path, text, error, true)) {
    throw ConfigError(path + ": " + error + " (a configuration file)");
  }
  return from_string(text, path);
}

ConfigNode ConfigNode::from_string(const std::string& text, const std::string& origin) {
  auto shared = std::make_shared<Shared>();
  shared->file = origin;
  try {
    shared->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (shared->root.IsNull()) shared->root = YAML::Node(YAML::NodeType::Map);
  if (!shared->root.IsMap()) throw ConfigError(origin + ": top level must be a mapping");
  refuse_duplicate_keys(shared->root, "", origin);
  YAML::Node root = shared->root;
  return ConfigNode(std::move(shared), root, "");
}

std::string ConfigNode::full_key(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigNode::where(const std::string& key) const {
  return shared_->file + ": " + full_key(key);
}

bool ConfigNode::has(const std::string& key) const { return node_[key].IsDefined(); }

bool ConfigNode::is_map(const std::string& key) const { return node_[key].IsMap(); }

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : node_) out.push_back(entry.first.Scalar());
  return out;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  YAML::Node value = node_[key];
  if (!value.IsDefined()) throw ConfigError(where(key) + ": missing section");
  if (!value.IsMap()) throw ConfigError(where(key) + ": must be a mapping");
  shared_->used.insert(full_key(key));
  return ConfigNode(shared_, value, full_key(key));
}

void ConfigNode::set(const std::string& assignment) const {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw ConfigError("--set " + assignment + ": expected KEY=VALUE");
  const std::string key = assignment.substr(0, equals);
  YAML::Node node = shared_->root;
  std::size_t at = 0;
  while (true) {
    const std::size_t dot = key.find('.', at);
    const std::string part =
        key.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
    if (part.empty()) throw ConfigError("--set " + assignment + ": empty key in '" + key + "'");
    if (dot == std::string::npos) {
      node[part] = assignment.substr(equals + 1);
      return;
    }
    YAML::Node next = node[part];
    if (next.IsDefined() && !next.IsMap())
      throw ConfigError(shared_->file + ": " + key.substr(0, dot) +
                        ": a value, not a section (--set " + assignment + ")");
    if (!next.IsDefined()) node[part] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[part]);
    at = dot + 1;
  }
}

std::vector<std::string> ConfigNode::texts(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (!value.IsDefined()) throw ConfigError(where(key) + ": missing value");
  if (!value.IsSequence()) throw ConfigError(where(key) + ": must be a list");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar()) throw ConfigError(where(key) + ": must be a list of single values");
    out.push_back(item.Scalar());
  }
  shared_->used.insert(full_key(key));
  return out;
}

YAML::Node ConfigNode::required_scalar(const std::string& key) const {
  YAML::Node value = node_[key];
  if (!value.IsDefined()) throw ConfigError(where(key) + ": missing value");
  if (!value.IsScalar()) throw ConfigError(where(key) + ": must be a single value");
  shared_->used.insert(full_key(key));
  return value;
}

double ConfigNode::to_number(const YAML::Node& value, const std::string& key) const {
  const std::string& raw = value.Scalar();
  const std::optional<double> parsed = parse_finite_number(raw);
  if (!parsed) throw ConfigError(where(key) + ": '" + raw + "' is not a finite number");
  return *parsed;
}

double ConfigNode::number(const std::string& key, double min, double max) const {
  const double value = to_number(required_scalar(key), key);
  if (value < min || value > max) {
    throw ConfigError(where(key) + ": " + node_[key].Scalar() + " is out of range " +
                      format_range(min, max));
  }
  return value;
}

double ConfigNode::number_or(const std::string& key, double fallback, double min,
                             double max) const {
  return has(key) ? number(key, min, max) : fallback;
}

std::int64_t ConfigNode::integer(const std::string& key, std::int64_t min, std::int64_t max) const {
  const YAML::Node value = required_scalar(key);
  const std::string& raw = value.Scalar();
  const std::optional<std::int64_t> integer = parse_decimal_integer(raw);
  if (!integer) throw ConfigError(where(key) + ": '" + raw + "' is not an integer");
  const std::int64_t parsed = *integer;
  if (parsed < min || parsed > max) {
    throw ConfigError(where(key) + ": " + raw + " is out of range [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
  }
  return parsed;
}

std::int64_t ConfigNode::integer_or(const std::string& key, std::int64_t fallback, std::int64_t min,
                                    std::int64_t max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

std::string ConfigNode::text(const std::string& key) const { return required_scalar(key).Scalar(); }

std::string ConfigNode::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string ConfigNode::choice(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  const std::string value = text(key);
  for (const auto& option : allowed) {
    if (value == option) return value;
  }
  std::string list;
  for (const auto& option : allowed) list += (list.empty() ? "" : ", ") + option;
  throw ConfigError(where(key) + ": '" + value + "' is not one of " + list);
}

bool ConfigNode::flag_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string value = text(key);
  if (value == "true") return true;
  if (value == "false") return false;
  throw ConfigError(where(key) + ": '" + value + "' is not true or false");
}

void ConfigNode::skip(const std::string& key) const {
  const std::function<void(const YAML::Node&, const std::string&)> mark =
      [&](const YAML::Node& node, const std::string& path) {
        shared_->used.insert(path);
        if (!node.IsMap()) return;
        for (const auto& entry : node) mark(entry.second, path + "." + entry.first.Scalar());
      };
  if (has(key)) mark(node_[key], full_key(key));
}

void ConfigNode::check_unused(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) return;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string full = path.empty() ? key : path + "." + key;
    if (shared_->used.count(full) == 0) {
      throw ConfigError(shared_->file + ": " + full + ": unknown key");
    }
    check_unused(entry.second, full);
  }
}

void ConfigNode::finish() const { check_unused(shared_->root, ""); }

}  // namespace aras::runtime
