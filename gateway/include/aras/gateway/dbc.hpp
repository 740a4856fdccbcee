// A Vector CAN database (DBC) as plain data, and its parser: the parts real files use — BO_, SG_
// (Intel and Motorola byte order, signed, any float form, min/max, unit, receivers, multiplexing
// M / m<k>), VAL_ tables, CM_ comments, BA_DEF_/BA_DEF_DEF_/BA_ attributes (GenMsgCycleTime),
// extended identifiers (bit 31 of the BO_ id). Other sections are skipped.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aras/runtime/user_error.hpp"

namespace aras::gateway {

// A DBC that cannot be read: "file:line: what".
class DbcError : public aras::runtime::UserError {
 public:
  using UserError::UserError;
};

struct DbcSignal {
  std::string name;
  int start_bit = 0;          // Intel: LSB; Motorola: MSB, sawtooth numbering [bit]
  int length = 1;             // [bit], 1..64
  bool little_endian = true;  // @1 Intel, @0 Motorola
  bool is_signed = false;     // '-' two's complement
  double factor = 1.0, offset = 0.0;
  double minimum = 0.0, maximum = 0.0;  // physical range; both 0 = unconstrained
  std::string unit;
  std::vector<std::string> receivers;
  enum class Multiplex { kNone, kMultiplexor, kMultiplexed } multiplex = Multiplex::kNone;
  std::int64_t multiplex_value = 0;  // for kMultiplexed: the multiplexor value it appears under
  std::map<std::int64_t, std::string> values;  // VAL_
  std::string comment;
  int line = 0;  // of its SG_ in the file, for errors [-]
};

struct DbcMessage {
  std::uint32_t id = 0;  // 11 or 29 bit identifier
  bool extended = false;
  std::string name;
  int dlc = 8;  // [byte]
  std::string transmitter;
  std::vector<DbcSignal> signals;
  std::string comment;
  std::optional<int> cycle_time_ms;  // GenMsgCycleTime, when set and > 0 [ms]
  int line = 0;                      // of its BO_ in the file, for errors [-]

  const DbcSignal* signal(const std::string& name) const;
};

struct Dbc {
  std::string version;
  std::vector<std::string> nodes;
  std::vector<DbcMessage> messages;
  std::string comment;  // the general CM_

  const DbcMessage* message(std::uint32_t id, bool extended) const;
  const DbcMessage* message(const std::string& name) const;
};

// Besides the syntax, what would make frames decode wrongly is refused here, at load, as
// "file:line: what": no message, duplicate message ids or names, duplicate signal names in a
// message, a DLC outside 1..8 (the gateway carries classic CAN frames), a signal reaching past
// its message's DLC, two signals sharing a bit (unless multiplexed under different values), a
// multiplexed signal without a multiplexor, a minimum above the maximum, a negative
// GenMsgCycleTime.
Dbc parse_dbc(const std::string& text, const std::string& origin);
Dbc load_dbc(const std::string& path);

}  // namespace aras::gateway
