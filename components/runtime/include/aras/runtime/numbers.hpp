// Numbers read from text a user wrote (a configuration value, a command-line argument): the
// whole text must be the number, so "1e-6x", " 3" and "" are refused rather than read in part.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace aras::runtime {

// A finite number in any form strtod reads ("0.5", "1e-6", "-3"); nullopt for anything else,
// with `infinite` (if given) telling an infinity or NaN from text that is no number at all.
std::optional<double> parse_finite_number(const std::string& text, bool* infinite = nullptr);

// A decimal integer that fits 64 bits ("-12", "0"); nullopt for anything else, including "010"
// and "0x10", which other readers would take as octal or hex, with `overflow` (if given) telling
// a decimal integer too large for 64 bits from text that is no integer.
std::optional<std::int64_t> parse_decimal_integer(const std::string& text,
                                                  bool* overflow = nullptr);

}  // namespace aras::runtime
