// YAML configuration with validation. Every value is read through a ConfigNode that knows the file
// and the key path, so that a bad value is reported as "FILE: KEY: problem" and the process can
// exit before it joins the bus. After loading, finish() rejects any key nobody asked for: a typo in
// a config file must not silently fall back to a default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "aras/runtime/user_error.hpp"

namespace aras::runtime {

// One-line, user-facing description of a configuration problem: "file: key: what is wrong".
class ConfigError : public UserError {
 public:
  using UserError::UserError;
};

class ConfigNode {
 public:
  // Reads and parses a YAML file; a missing or unparsable file is a ConfigError.
  static ConfigNode load_file(const std::string& path);
  // Parses YAML text; `origin` names it in errors (for tests and embedded defaults).
  static ConfigNode from_string(const std::string& text, const std::string& origin);

  bool has(const std::string& key) const;
  // `key` holds a nested mapping (rather than a single value).
  bool is_map(const std::string& key) const;
  // This mapping's keys in file order (for sections whose keys are names, e.g. topics).
  std::vector<std::string> keys() const;
  // A nested mapping; required unless has(key) was checked.
  ConfigNode child(const std::string& key) const;

  // Numbers, required or with a fallback, inside [min, max].
  double number(const std::string& key, double min, double max) const;
  double number_or(const std::string& key, double fallback, double min, double max) const;
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max) const;
  std::int64_t integer_or(const std::string& key, std::int64_t fallback, std::int64_t min,
                          std::int64_t max) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // Replaces (or adds) one value of the file from "section.key=value" (a launch file's or a
  // bench's variation of the shipped file); what the component then does not read is an unknown
  // key like any other. ConfigError for a malformed assignment or a path through a value.
  void set(const std::string& assignment) const;
  // A list of single values (`[a, b]` or one `- item` per line), as strings.
  std::vector<std::string> texts(const std::string& key) const;
  // One of `allowed`.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  bool flag_or(const std::string& key, bool fallback) const;

  // Marks `key` and everything below it as read: it belongs to another loader (for a tool that
  // reads only part of a node's file).
  void skip(const std::string& key) const;

  // Throws for the first key anywhere in the file that no accessor has read.
  void finish() const;

  // "file: path.key" for messages of callers that validate relations between keys.
  std::string where(const std::string& key) const;
  const std::string& file() const { return shared_->file; }

 private:
  struct Shared {
    std::string file;
    YAML::Node root;
    std::set<std::string> used;  // full dotted paths read so far
  };
  ConfigNode(std::shared_ptr<Shared> shared, YAML::Node node, std::string path);

  std::string full_key(const std::string& key) const;
  YAML::Node required_scalar(const std::string& key) const;
  double to_number(const YAML::Node& value, const std::string& key) const;
  void check_unused(const YAML::Node& node, const std::string& path) const;

  std::shared_ptr<Shared> shared_;
  YAML::Node node_;
  std::string path_;
};

}  // namespace aras::runtime
