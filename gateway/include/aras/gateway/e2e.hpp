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

// Receiver side: one counter history per message identifier.
class E2eChecker {
 public:
  E2eResult check(const DbcMessage& message, const E2eSignals& signals, const CanFrame& frame);

 private:
  std::map<std::uint32_t, int> last_counter_;
};

// Sender side: writes the next counter value and the CRC into the frame.
class E2eProtector {
 public:
  void protect(const DbcMessage& message, const E2eSignals& signals, CanFrame& frame);

 private:
  std::map<std::uint32_t, int> next_counter_;
};

}  // namespace aras::gateway
