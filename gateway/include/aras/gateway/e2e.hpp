// End-to-end protection as the vehicle's DBC defines it (its general comment): every message with
// a <Name>Counter and a <Name>CRC signal carries a 4-bit counter that increments by one (mod 16)
// per transmission and a CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF, no reflection) over
// the identifier's two bytes (low first) and payload bytes 0 to 6.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"

namespace aras::gateway {

std::uint8_t crc8_sae_j1850(const std::uint8_t* data, std::size_t length);

// The CRC of a frame of `id` with `payload` (bytes 0..6 used).
std::uint8_t e2e_crc(std::uint32_t id, const std::uint8_t* payload);

struct E2eSignals {
  const DbcSignal* counter = nullptr;
  const DbcSignal* crc = nullptr;
};

// The message's protection signals, if it has both.
std::optional<E2eSignals> e2e_signals(const DbcMessage& message);

enum class E2eResult { kOk, kBadCrc, kRepeatedCounter, kSkippedCounter, kTooShort };
const char* to_string(E2eResult result);

// Receiver side: one counter history per message identifier. A counter that advanced by up to
// `max_delta_counter` since the last good frame is accepted, the frames in between counted as
// lost (AUTOSAR E2E's MaxDeltaCounter): with 1, one lost or corrupted frame would also cost the
// good frame after it. A repeated counter, or a larger jump, is refused; the history follows the
// refused frame either way, so the next one in sequence is good again.
class E2eChecker {
 public:
  explicit E2eChecker(int max_delta_counter = 1) : max_delta_(max_delta_counter) {}

  E2eResult check(const DbcMessage& message, const E2eSignals& signals, const CanFrame& frame);
  // Frames the counter says were lost just before the frame last accepted [-].
  int last_lost() const { return last_lost_; }

 private:
  int max_delta_;  // [-], 1..15
  int last_lost_ = 0;
  std::map<std::uint32_t, int> last_counter_;
};

// Sender side: writes the next counter value and the CRC into the frame.
class E2eProtector {
 public:
  void protect(const DbcMessage& message, const E2eSignals& signals, CanFrame& frame);
  // Advances the message's counter by `count` without sending (fault injection: a counter jump).
  void skip(const DbcMessage& message, int count);

 private:
  std::map<std::uint32_t, int> next_counter_;
};

}  // namespace aras::gateway
