#include "aras/gateway/dbc.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "aras/runtime/files.hpp"

namespace aras::gateway {

namespace {

struct Token {
  enum class Kind { kWord, kNumber, kString, kPunct, kEnd } kind = Kind::kEnd;
  std::string text;
  int line = 0;
  int column = 0;
};

// Words, numbers (any float form), "strings" (may span lines) and single punctuation.
class Lexer {
 public:
  Lexer(const std::string& text, const std::string& origin) : text_(text), origin_(origin) {}

  Token next() {
    skip_space();
    Token t;
    t.line = line_;
    t.column = column_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    if (c == '"') {
      advance();
      t.kind = Token::Kind::kString;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) advance();
        t.text += text_[pos_];
        advance();
      }
      if (pos_ >= text_.size()) fail(t.line, "unterminated string");
      advance();
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        ((c == '-' || c == '+' || c == '.') && pos_ + 1 < text_.size() &&
         (std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])) || text_[pos_ + 1] == '.'))) {
      t.kind = Token::Kind::kNumber;
      while (pos_ < text_.size()) {
        const char d = text_[pos_];
        const bool exponent_sign = (d == '-' || d == '+') && !t.text.empty() &&
                                   (t.text.back() == 'e' || t.text.back() == 'E');
        if (std::isalnum(static_cast<unsigned char>(d)) || d == '.' || exponent_sign ||
            ((d == '-' || d == '+') && t.text.empty())) {
          t.text += d;
          advance();
        } else {
          break;
        }
      }
      return t;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      t.kind = Token::Kind::kWord;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
        t.text += text_[pos_];
        advance();
      }
      return t;
    }
    t.kind = Token::Kind::kPunct;
    t.text = std::string(1, c);
    advance();
    return t;
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw DbcError(origin_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 0;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) advance();
  }

  const std::string& text_;
  const std::string& origin_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 0;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& origin) : lexer_(text, origin) { shift(); }

  Dbc parse() {
    while (current_.kind != Token::Kind::kEnd) statement();
    validate();
    return std::move(dbc_);
  }

 private:
  void shift() { current_ = lexer_.next(); }
  [[noreturn]] void fail(const std::string& what) const { lexer_.fail(current_.line, what); }

  Token take(Token::Kind kind, const char* what) {
    if (current_.kind != kind) {
      fail(std::string("expected ") + what + ", found '" + current_.text + "'");
    }
    Token t = current_;
    shift();
    return t;
  }
  void expect(const char* punct) {
    if (current_.kind != Token::Kind::kPunct || current_.text != punct) {
      fail(std::string("expected '") + punct + "', found '" + current_.text + "'");
    }
    shift();
  }
  bool at(const char* punct) const {
    return current_.kind == Token::Kind::kPunct && current_.text == punct;
  }
  double number() {
    const Token t = take(Token::Kind::kNumber, "a number");
    char* end = nullptr;
    const double value = std::strtod(t.text.c_str(), &end);
    if (*end != '\0' || !std::isfinite(value))
      lexer_.fail(t.line, "'" + t.text + "' is not a number");
    return value;
  }
  std::int64_t integer() {
    const Token t = take(Token::Kind::kNumber, "an integer");
    char* end = nullptr;
    const long long value = std::strtoll(t.text.c_str(), &end, 10);
    if (*end != '\0') lexer_.fail(t.line, "'" + t.text + "' is not an integer");
    return value;
  }
  // Skips to the end of the statement begun on `line`: its ';' or the next word at the start
  // of a later line.
  void skip_statement(int line) {
    while (current_.kind != Token::Kind::kEnd) {
      if (at(";")) {
        shift();
        return;
      }
      if (current_.kind == Token::Kind::kWord && current_.column == 0 && current_.line != line)
        return;
      shift();
    }
  }

  DbcMessage* message_by_raw_id(std::int64_t raw) {
    const bool extended = (raw & 0x80000000LL) != 0;
    const auto id = static_cast<std::uint32_t>(raw & 0x1FFFFFFF);
    for (DbcMessage& m : dbc_.messages) {
      if (m.id == id && m.extended == extended) return &m;
    }
    fail("no message with id " + std::to_string(raw));
  }
  DbcSignal* signal_of(DbcMessage& m, const std::string& name) {
    for (DbcSignal& s : m.signals) {
      if (s.name == name) return &s;
    }
    fail("message " + m.name + " has no signal " + name);
  }

  void statement() {
    const Token keyword = take(Token::Kind::kWord, "a keyword");
    start_line_ = keyword.line;
    const std::string& k = keyword.text;
    if (k == "VERSION") {
      dbc_.version = take(Token::Kind::kString, "a version string").text;
    } else if (k == "NS_") {
      expect(":");
      while (current_.kind == Token::Kind::kWord && current_.column > 0) shift();
    } else if (k == "BS_") {
      expect(":");
      skip_statement(start_line_);
    } else if (k == "BU_") {
      expect(":");
      while (current_.kind == Token::Kind::kWord && current_.line == keyword.line) {
        dbc_.nodes.push_back(current_.text);
        shift();
      }
    } else if (k == "BO_") {
      message();
    } else if (k == "SG_") {
      if (dbc_.messages.empty()) fail("SG_ before any BO_");
      dbc_.messages.back().signals.push_back(signal());
    } else if (k == "CM_") {
      comment();
    } else if (k == "BA_") {
      attribute();
    } else if (k == "VAL_") {
      value_table();
    } else {
      skip_statement(
          start_line_);  // BA_DEF_, BA_DEF_DEF_, VAL_TABLE_, SIG_VALTYPE_, BO_TX_BU_, ...
    }
  }

  void message() {
    DbcMessage m;
    m.line = start_line_;
    const std::int64_t raw = integer();
    if (raw < 0 || raw > 0xFFFFFFFFLL) fail("message id out of range");
    m.extended = (raw & 0x80000000LL) != 0;
    m.id = static_cast<std::uint32_t>(raw & 0x1FFFFFFF);
    if (!m.extended && m.id > 0x7FF) fail("standard id above 0x7FF without the extended bit");
    m.name = take(Token::Kind::kWord, "a message name").text;
    expect(":");
    const std::int64_t dlc = integer();
    if (dlc < 0 || dlc > 64)
      fail("message " + m.name + ": dlc " + std::to_string(dlc) + " out of range");
    m.dlc = static_cast<int>(dlc);
    m.transmitter = take(Token::Kind::kWord, "a transmitter").text;
    dbc_.messages.push_back(std::move(m));
  }

  DbcSignal signal() {
    DbcSignal s;
    const int line = current_.line;
    s.line = line;
    s.name = take(Token::Kind::kWord, "a signal name").text;
    if (current_.kind == Token::Kind::kWord && current_.text != ":") {
      const std::string mux = current_.text;
      if (mux == "M") {
        s.multiplex = DbcSignal::Multiplex::kMultiplexor;
      } else if (mux.size() > 1 && mux[0] == 'm' &&
                 std::isdigit(static_cast<unsigned char>(mux[1]))) {
        s.multiplex = DbcSignal::Multiplex::kMultiplexed;
        s.multiplex_value = std::strtoll(mux.c_str() + 1, nullptr, 10);
        // "m3M": multiplexed and itself a multiplexor (extended multiplexing), kept as multiplexed.
      } else {
        fail("signal " + s.name + ": unknown multiplex indicator '" + mux + "'");
      }
      shift();
    }
    expect(":");
    s.start_bit = static_cast<int>(integer());
    expect("|");
    s.length = static_cast<int>(integer());
    expect("@");
    const Token order = take(Token::Kind::kNumber, "byte order 0 or 1");
    // The lexer reads "1+" / "1-" as one number token when a sign follows a digit; split it.
    std::string order_text = order.text;
    char sign = 0;
    if (!order_text.empty() && (order_text.back() == '+' || order_text.back() == '-')) {
      sign = order_text.back();
      order_text.pop_back();
    }
    if (order_text != "0" && order_text != "1")
      lexer_.fail(order.line, "byte order must be 0 or 1");
    s.little_endian = order_text == "1";
    if (sign == 0) {
      if (!at("+") && !at("-")) fail("signal " + s.name + ": expected '+' or '-'");
      sign = current_.text[0];
      shift();
    }
    s.is_signed = sign == '-';
    if (s.length < 1 || s.length > 64)
      lexer_.fail(line, "signal " + s.name + ": length out of range");
    if (s.start_bit < 0 || s.start_bit > 511)
      lexer_.fail(line, "signal " + s.name + ": start bit out of range");
    expect("(");
    s.factor = number();
    expect(",");
    s.offset = number();
    expect(")");
    expect("[");
    s.minimum = number();
    expect("|");
    s.maximum = number();
    expect("]");
    s.unit = take(Token::Kind::kString, "a unit string").text;
    while (current_.kind == Token::Kind::kWord && current_.line == line) {
      s.receivers.push_back(current_.text);
      shift();
      if (at(",")) shift();
    }
    if (s.factor == 0.0) lexer_.fail(line, "signal " + s.name + ": factor 0");
    return s;
  }

  void comment() {
    if (current_.kind == Token::Kind::kString) {
      dbc_.comment = current_.text;
      shift();
    } else {
      const std::string target = take(Token::Kind::kWord, "BU_, BO_ or SG_").text;
      if (target == "BO_") {
        DbcMessage* m = message_by_raw_id(integer());
        m->comment = take(Token::Kind::kString, "a comment").text;
      } else if (target == "SG_") {
        DbcMessage* m = message_by_raw_id(integer());
        DbcSignal* s = signal_of(*m, take(Token::Kind::kWord, "a signal name").text);
        s->comment = take(Token::Kind::kString, "a comment").text;
      } else {
        skip_statement(start_line_);
        return;
      }
    }
    expect(";");
  }

  void attribute() {
    const std::string name = take(Token::Kind::kString, "an attribute name").text;
    if (current_.kind == Token::Kind::kWord && current_.text == "BO_") {
      shift();
      DbcMessage* m = message_by_raw_id(integer());
      if (name == "GenMsgCycleTime") {
        const double value = number();
        if (value < 0) fail("message " + m->name + ": negative GenMsgCycleTime");
        if (value > 0) m->cycle_time_ms = static_cast<int>(value);
      } else {
        skip_statement(start_line_);
        return;
      }
      expect(";");
      return;
    }
    skip_statement(start_line_);
  }

  void value_table() {
    if (current_.kind != Token::Kind::kNumber) {  // VAL_ of an environment variable
      skip_statement(start_line_);
      return;
    }
    DbcMessage* m = message_by_raw_id(integer());
    DbcSignal* s = signal_of(*m, take(Token::Kind::kWord, "a signal name").text);
    while (current_.kind == Token::Kind::kNumber) {
      const std::int64_t value = integer();
      s->values[value] = take(Token::Kind::kString, "a value description").text;
    }
    expect(";");
  }

  // The bit positions a signal occupies; false when it reaches past `frame_bits`.
  static bool bits_of(const DbcSignal& s, int frame_bits, std::vector<int>& out) {
    out.clear();
    int position = s.start_bit;
    for (int k = 0; k < s.length; ++k) {
      if (s.little_endian) position = s.start_bit + k;
      if (position < 0 || position >= frame_bits) return false;
      out.push_back(position);
      if (!s.little_endian) position = (position % 8 == 0) ? position + 15 : position - 1;
    }
    return true;
  }

  // Whether two signals can be in one frame: not if they are multiplexed under different
  // multiplexor values. Signals that can must not share a bit.
  static bool may_coexist(const DbcSignal& a, const DbcSignal& b) {
    using Multiplex = DbcSignal::Multiplex;
    return !(a.multiplex == Multiplex::kMultiplexed && b.multiplex == Multiplex::kMultiplexed &&
             a.multiplex_value != b.multiplex_value);
  }

  void validate() const {
    if (dbc_.messages.empty()) lexer_.fail(1, "no message (BO_) in the DBC");
    std::map<std::pair<std::uint32_t, bool>, const DbcMessage*> ids;
    std::map<std::string, const DbcMessage*> names;
    std::vector<int> bits;
    for (const DbcMessage& m : dbc_.messages) {
      if (!ids.emplace(std::pair{m.id, m.extended}, &m).second) {
        lexer_.fail(m.line, "message " + m.name + ": id " + std::to_string(m.id) +
                                " is also message " + ids[{m.id, m.extended}]->name + "'s");
      }
      if (!names.emplace(m.name, &m).second)
        lexer_.fail(m.line, "message name " + m.name + " used twice");
      if (m.dlc < 1 || m.dlc > 8) {
        lexer_.fail(m.line, "message " + m.name + ": DLC " + std::to_string(m.dlc) +
                                ", the gateway carries classic CAN frames of 1 to 8 bytes");
      }
      bool has_multiplexor = false;
      for (const DbcSignal& s : m.signals)
        has_multiplexor = has_multiplexor || s.multiplex == DbcSignal::Multiplex::kMultiplexor;
      std::map<int, std::vector<const DbcSignal*>> on_bit;
      std::map<std::string, int> signal_names;
      for (const DbcSignal& s : m.signals) {
        const std::string what = "signal " + m.name + "." + s.name;
        if (!signal_names.emplace(s.name, s.line).second) lexer_.fail(s.line, what + " twice");
        if (s.minimum > s.maximum) lexer_.fail(s.line, what + ": minimum above maximum");
        if (s.multiplex == DbcSignal::Multiplex::kMultiplexed && !has_multiplexor) {
          lexer_.fail(s.line, what + ": multiplexed, but the message has no multiplexor (M)");
        }
        if (!bits_of(s, m.dlc * 8, bits)) {
          lexer_.fail(s.line,
                      what + " reaches past the message's " + std::to_string(m.dlc) + " bytes");
        }
        for (const int bit : bits) {
          for (const DbcSignal* other : on_bit[bit]) {
            if (may_coexist(*other, s)) {
              lexer_.fail(s.line,
                          what + " shares bit " + std::to_string(bit) + " with " + other->name);
            }
          }
          on_bit[bit].push_back(&s);
        }
      }
    }
  }

  mutable Lexer lexer_;
  Token current_;
  int start_line_ = 0;  // line of the statement being parsed
  Dbc dbc_;
};

}  // namespace

const DbcSignal* DbcMessage::signal(const std::string& wanted) const {
  for (const DbcSignal& s : signals) {
    if (s.name == wanted) return &s;
  }
  return nullptr;
}

const DbcMessage* Dbc::message(std::uint32_t id, bool extended) const {
  for (const DbcMessage& m : messages) {
    if (m.id == id && m.extended == extended) return &m;
  }
  return nullptr;
}

const DbcMessage* Dbc::message(const std::string& wanted) const {
  for (const DbcMessage& m : messages) {
    if (m.name == wanted) return &m;
  }
  return nullptr;
}

Dbc parse_dbc(const std::string& text, const std::string& origin) {
  return Parser(text, origin).parse();
}

Dbc load_dbc(const std::string& path) {
  std::string text, error;
  if (!runtime::read_user_file(path, text, error))
    throw DbcError(path + ": " + error + " (a DBC file)");
  return parse_dbc(text, path);
}

}  // namespace aras::gateway
