// A small streaming JSON writer: one object per line for scripts (compact) or indented for people.
// Non-finite numbers have no JSON form and are written as null.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aras::runtime {

class JsonWriter {
 public:
  explicit JsonWriter(bool indented = false) : indented_(indented) {}

  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view name);

  void value(double number);
  void value(std::int64_t number);
  void value(std::uint64_t number);
  void value(bool flag);
  void value(std::string_view text);
  // Without this a string literal would convert to bool.
  void value(const char* text) { value(std::string_view(text)); }
  void null();

  // key(name) then value(v), for the common case of a scalar member.
  template <class T>
  void field(std::string_view name, T v) {
    key(name);
    value(v);
  }

  const std::string& str() const { return out_; }
  void clear();

 private:
  void before_value();
  void newline();

  struct Level {
    bool is_object;
    bool empty;
  };
  bool indented_;
  bool after_key_ = false;
  std::vector<Level> levels_;
  std::string out_;
};

// `text` as a quoted, escaped JSON string.
std::string json_quote(std::string_view text);

}  // namespace aras::runtime
