// Bit-exact DBC signal decoding and encoding, as DBC semantics (and canmatrix) define them:
// Intel (@1) signals count up from their LSB start bit; Motorola (@0) signals start at their MSB
// and continue through lower bits, then into the next byte's bit 7 (the "sawtooth" numbering).
#pragma once

#include <cstdint>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"

namespace aras::gateway {

// The raw (unscaled, sign-extended when signed) value; false if the signal reaches past the
// frame's length.
bool decode_raw(const DbcSignal& signal, const CanFrame& frame, std::int64_t& raw);

// raw * factor + offset.
double to_physical(const DbcSignal& signal, std::int64_t raw);

// physical -> raw, rounded; false if it does not fit the signal's bits.
bool to_raw(const DbcSignal& signal, double physical, std::int64_t& raw);

// Writes the raw bits into the frame (leaving the other bits); false past the frame's length.
bool encode_raw(const DbcSignal& signal, std::int64_t raw, CanFrame& frame);

struct DecodedSignal {
  const DbcSignal* signal = nullptr;
  std::int64_t raw = 0;
  double value = 0.0;    // physical, in the signal's unit
  bool in_range = true;  // inside [minimum, maximum] (always, if both are 0)
};

// Every signal present in the frame: plain ones, the multiplexor, and those multiplexed under its
// current value. False if a signal reaches past the frame's length.
bool decode_message(const DbcMessage& message, const CanFrame& frame,
                    std::vector<DecodedSignal>& out);

}  // namespace aras::gateway
