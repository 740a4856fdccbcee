// libFuzzer target: bytes as candump log lines, as CAN frames decoded by the vehicle DBC with E2E
// checks, as a udp-multicast datagram, and as DBC text. Bad input may only be rejected: no crash,
// no hang, no UB.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/candump.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/signal_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aras::gateway;
  static const Dbc vehicle = load_dbc(ARAS_CAN_DBC);
  static E2eChecker checker;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<DecodedSignal> decoded;

  // As a candump log.
  std::istringstream lines(text);
  std::string line, error;
  CanFrame frame;
  while (std::getline(lines, line)) {
    if (!parse_candump_line(line, frame, error)) continue;
    (void)format_candump_line(frame);
    if (const DbcMessage* m = vehicle.message(frame.id, frame.extended)) {
      if (decode_message(*m, frame, decoded)) {
        if (const auto e2e = e2e_signals(*m)) (void)checker.check(*m, *e2e, frame);
      }
    }
  }
  // As a raw frame: the first two bytes choose the identifier, the rest is payload.
  if (size >= 2) {
    CanFrame raw;
    raw.id =
        (static_cast<std::uint32_t>(data[0]) | (static_cast<std::uint32_t>(data[1]) << 8)) & 0x7FF;
    raw.length = static_cast<std::uint8_t>(std::min<std::size_t>(size - 2, 8));
    for (std::size_t i = 0; i < raw.length; ++i) raw.data[i] = data[2 + i];
    for (const DbcMessage& m : vehicle.messages) (void)decode_message(m, raw, decoded);
  }
  // As a udp-multicast datagram.
  CanFrame datagram;
  (void)decode_udp_multicast_datagram(reinterpret_cast<const char*>(data), size, datagram);
  // As a DBC, with its load-time consistency checks.
  try {
    const Dbc dbc = parse_dbc(text, "fuzz.dbc");
    for (const DbcMessage& m : dbc.messages) (void)decode_message(m, frame, decoded);
  } catch (const DbcError&) {
  }
  return 0;
}
