#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace aras::gateway {

// One classic or FD CAN frame as every backend delivers it.
struct CanFrame {
  double timestamp = 0.0;  // receive time, backend clock [s]
  std::string channel;     // e.g. "can0"
  std::uint32_t id = 0;    // 11 or 29 bit identifier
  bool extended = false;
  bool rtr = false;         // remote request: no data
  bool error = false;       // error frame
  bool fd = false;          // CAN FD frame
  bool brs = false;         // FD bit rate switch
  bool esi = false;         // FD error state indicator
  std::uint8_t length = 0;  // payload bytes, 0..8 classic, 0..64 FD
  std::array<std::uint8_t, 64> data{};
};

}  // namespace aras::gateway
