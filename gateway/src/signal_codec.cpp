#include "aras/gateway/signal_codec.hpp"

#include <cmath>

namespace aras::gateway {

namespace {

// Bit positions (byte * 8 + bit in byte) of the signal from its MSB to its LSB.
template <class F>
bool for_each_bit_msb_first(const DbcSignal& s, std::size_t frame_bits, F&& f) {
  if (s.little_endian) {
    for (int k = s.length - 1; k >= 0; --k) {
      const int position = s.start_bit + k;
      if (static_cast<std::size_t>(position) >= frame_bits) return false;
      f(position);
    }
    return true;
  }
  int position = s.start_bit;
  for (int k = 0; k < s.length; ++k) {
    if (position < 0 || static_cast<std::size_t>(position) >= frame_bits) return false;
    f(position);
    position = (position % 8 == 0) ? position + 15 : position - 1;
  }
  return true;
}

}  // namespace

bool decode_raw(const DbcSignal& signal, const CanFrame& frame, std::int64_t& raw) {
  std::uint64_t bits = 0;
  const bool fits = for_each_bit_msb_first(signal, frame.length * 8u, [&](int position) {
    bits =
        (bits << 1) | ((frame.data[static_cast<std::size_t>(position / 8)] >> (position % 8)) & 1u);
  });
  if (!fits) return false;
  if (signal.is_signed && signal.length < 64 && (bits >> (signal.length - 1)) & 1u) {
    bits |= ~std::uint64_t{0} << signal.length;  // sign extension
  }
  raw = static_cast<std::int64_t>(bits);  // unsigned 64-bit values keep their bit pattern
  return true;
}

double to_physical(const DbcSignal& signal, std::int64_t raw) {
  const double value = signal.is_signed ? static_cast<double>(raw)
                                        : static_cast<double>(static_cast<std::uint64_t>(raw));
  return value * signal.factor + signal.offset;
}

bool to_raw(const DbcSignal& signal, double physical, std::int64_t& raw) {
  if (!std::isfinite(physical)) return false;
  const double scaled = std::round((physical - signal.offset) / signal.factor);
  const double lo = signal.is_signed ? -std::ldexp(1.0, signal.length - 1) : 0.0;
  const double hi = signal.is_signed ? std::ldexp(1.0, signal.length - 1) - 1.0
                                     : std::ldexp(1.0, signal.length) - 1.0;
  if (scaled < lo || scaled > hi) return false;
  raw = signal.is_signed ? static_cast<std::int64_t>(scaled)
                         : static_cast<std::int64_t>(static_cast<std::uint64_t>(scaled));
  return true;
}

bool encode_raw(const DbcSignal& signal, std::int64_t raw, CanFrame& frame) {
  const auto bits = static_cast<std::uint64_t>(raw);
  int k = signal.length - 1;  // bit of raw written next, MSB first
  return for_each_bit_msb_first(signal, frame.length * 8u, [&](int position) {
    auto& byte = frame.data[static_cast<std::size_t>(position / 8)];
    const auto mask = static_cast<std::uint8_t>(1u << (position % 8));
    if ((bits >> k) & 1u) {
      byte = static_cast<std::uint8_t>(byte | mask);
    } else {
      byte = static_cast<std::uint8_t>(byte & ~mask);
    }
    --k;
  });
}

bool decode_message(const DbcMessage& message, const CanFrame& frame,
                    std::vector<DecodedSignal>& out) {
  out.clear();
  std::int64_t selector = 0;
  bool has_selector = false;
  for (const DbcSignal& s : message.signals) {
    if (s.multiplex != DbcSignal::Multiplex::kMultiplexor) continue;
    if (!decode_raw(s, frame, selector)) return false;
    has_selector = true;
  }
  for (const DbcSignal& s : message.signals) {
    if (s.multiplex == DbcSignal::Multiplex::kMultiplexed &&
        (!has_selector || s.multiplex_value != selector)) {
      continue;
    }
    DecodedSignal d;
    d.signal = &s;
    if (!decode_raw(s, frame, d.raw)) return false;
    d.value = to_physical(s, d.raw);
    const bool constrained = s.minimum != 0.0 || s.maximum != 0.0;
    d.in_range = !constrained || (d.value >= s.minimum - 1e-9 * std::abs(s.factor) &&
                                  d.value <= s.maximum + 1e-9 * std::abs(s.factor));
    out.push_back(d);
  }
  return true;
}

}  // namespace aras::gateway
