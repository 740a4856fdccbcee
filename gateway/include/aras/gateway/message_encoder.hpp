// Frames from physical values, as every sender on the vehicle's bus builds them: the message's
// identifier and DLC from the DBC, each signal's physical value through its factor and offset,
// then the E2E counter and CRC where the message has them. The gateway's transmit path and the
// ride simulator's emulated sensors both send through it, so what the simulator puts on the bus
// is exactly what the gateway would accept from a real ECU.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"

namespace aras::gateway {

// A zeroed frame of `message`: identifier, extended flag and DLC.
CanFrame blank_frame(const DbcMessage& message);

// Writes `physical` (the signal's unit) into `frame`; false with `error` ("IMU_Rates.IMU_RollRate:
// 4.0 does not fit") when the raw value does not fit the signal's bits. Values outside the DBC's
// [minimum, maximum] that fit the bits are written as they are: a receiver judges the range.
bool set_physical(const DbcSignal& signal, double physical, CanFrame& frame, std::string& error);

class MessageEncoder {
 public:
  // `dbc` outlives the encoder.
  explicit MessageEncoder(const Dbc& dbc) : dbc_(dbc) {}

  // Message `name` from physical values by signal name (signals not named are 0), E2E-protected:
  // the helper every sender uses. False with `error` naming message and signal for an unknown
  // message or signal, or a value that does not fit.
  bool encode(const std::string& name, const std::vector<std::pair<std::string, double>>& values,
              CanFrame& frame, std::string& error);
  // The same with the signals already resolved (a sender in a loop: no lookup, no allocation).
  using Values = std::vector<std::pair<const DbcSignal*, double>>;
  bool encode(const DbcMessage& message, const Values& values, CanFrame& frame, std::string& error);
  // The E2E counter and CRC of an already filled frame of `message` (nothing if it has none).
  void protect(const DbcMessage& message, CanFrame& frame);
  // The next `count` counter values of `message` are never sent: a receiver sees a jump.
  void skip_counter(const DbcMessage& message, int count);

  const Dbc& dbc() const { return dbc_; }

 private:
  const Dbc& dbc_;
  E2eProtector protector_;
  std::map<const DbcMessage*, std::optional<E2eSignals>> e2e_;  // looked up once per message
};

}  // namespace aras::gateway
