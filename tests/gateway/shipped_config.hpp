// The vehicle's DBC and the shipped gateway mapping (config/can/), loaded once, and frames of its
// messages as their senders write them: shared by the gateway's tests and benchmark.
#pragma once

#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/mapping.hpp"
#include "aras/gateway/signal_codec.hpp"

namespace aras::gateway::testing_support {

inline const Dbc& vehicle_dbc() {
  static const Dbc dbc = load_dbc(ARAS_CAN_CONFIG_DIR "/motorcycle.dbc");
  return dbc;
}

inline std::string shipped_mapping_text() {
  std::ifstream in(ARAS_CAN_CONFIG_DIR "/gateway.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline const GatewayMapping& shipped_mapping() {
  static const auto config =
      runtime::ConfigNode::from_string(shipped_mapping_text(), "gateway.yaml");
  static const GatewayMapping mapping = load_mapping(config, vehicle_dbc());
  return mapping;
}

// A frame of `message` with the given raw signal values, counter and CRC as its sender writes
// them.
inline CanFrame protected_frame(const std::string& message,
                                const std::map<std::string, std::int64_t>& raw,
                                E2eProtector& protector) {
  const DbcMessage& m = *vehicle_dbc().message(message);
  CanFrame frame;
  frame.id = m.id;
  frame.length = static_cast<std::uint8_t>(m.dlc);
  for (const auto& [signal, value] : raw) encode_raw(*m.signal(signal), value, frame);
  protector.protect(m, *e2e_signals(m), frame);
  return frame;
}

}  // namespace aras::gateway::testing_support
