#include "aras/runtime/numbers.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace aras::runtime {

std::optional<double> parse_finite_number(const std::string& text, bool* infinite) {
  if (infinite != nullptr) *infinite = false;
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  if (!std::isfinite(value)) {
    if (infinite != nullptr) *infinite = true;
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_decimal_integer(const std::string& text, bool* overflow) {
  if (overflow != nullptr) *overflow = false;
  const std::size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
  if (text.size() == sign || (text[sign] == '0' && text.size() > sign + 1)) return std::nullopt;
  for (std::size_t i = sign; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return std::nullopt;
  }
  errno = 0;
  const long long value = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    if (overflow != nullptr) *overflow = true;
    return std::nullopt;
  }
  return value;
}

}  // namespace aras::runtime
