// The vehicle-specific part of the gateway, from config/can/gateway.yaml: which DBC signals fill
// which fields of which bus topic, which status bits make a field invalid, and which topic
// fields are encoded into which transmitted message. Fields are known by their IDL names through
// the bus table, so a new topic or field needs a DBC and this mapping, no C++. Plus the two
// pieces of logic around it: assembling topic samples from decoded frames, and encoding a topic
// sample into a frame.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/runtime/bus.hpp"
#include "aras/runtime/config.hpp"

namespace aras::gateway {

struct SignalRef {
  const DbcMessage* message = nullptr;
  const DbcSignal* signal = nullptr;
};

// A topic field as the IDL declares it (from the bus table: runtime::TopicInfo::fields).
struct FieldRef {
  std::size_t index = 0;                     // into TopicInfo::fields [-]
  const runtime::FieldInfo* info = nullptr;  // name, kind, range, enumerators
};

struct FieldRule {
  FieldRef field;
  SignalRef source;
  double scale = 1.0;  // physical value * scale = field value (SI)
  int bit = -1;        // >= 0: the field is this bit of the raw value (0 or 1)
  // Enumeration fields: DBC raw value -> enumerator index (from `values: {ENUMERATOR: raw}`).
  std::map<std::int64_t, std::size_t> enumerators;
};

struct ValidityRule {
  FieldRef field;  // a boolean
  SignalRef source;
  std::uint64_t fault_mask = 0;  // invalid while raw & fault_mask != 0
  bool at_least = false;         // else: invalid while the physical value < minimum
  double minimum = 0.0;
};

struct ReceiveMapping {
  const runtime::TopicInfo* topic = nullptr;
  const DbcMessage* publish_on = nullptr;
  std::vector<FieldRule> fields;
  std::vector<ValidityRule> validity;
};

struct TransmitRule {
  const DbcSignal* signal = nullptr;
  FieldRef field;
  double scale = 1.0;
  // Enumeration fields: enumerator index -> DBC raw value; empty where the mapping gives none.
  std::vector<std::optional<std::int64_t>> raw_of_enumerator;
  // `negative: NAME`: a negative value ("none", e.g. no event ahead) goes out as the raw value
  // the signal's VAL_ table names NAME, not clamped into the range.
  std::optional<std::int64_t> raw_when_negative;
};

struct TransmitMapping {
  const runtime::TopicInfo* topic = nullptr;
  const DbcMessage* message = nullptr;
  std::vector<TransmitRule> signals;
};

struct GatewayMapping {
  std::vector<ReceiveMapping> receive;
  std::vector<TransmitMapping> transmit;
};

// Reads the `receive` and `transmit` sections: every topic must be a bus topic, every field one
// of its type's numbers, booleans or enums (by IDL name), every message and signal in `dbc`.
// An enumeration field maps by enumerator name (`values: {ENUMERATOR: raw}`), never by index.
GatewayMapping load_mapping(const runtime::ConfigNode& config, const Dbc& dbc);

// The enumerators of transmitted fields that the mapping gives no DBC value ("aras/warning.level:
// WARNING_LEVEL_X"): such a sample cannot go out on CAN, and the gateway says so at start.
std::vector<std::string> unmapped_enumerators(const GatewayMapping& mapping);

// A topic sample in the terms of its mapping, before the node writes it into its IDL type.
struct TopicSample {
  const ReceiveMapping* mapping = nullptr;
  std::vector<double> values;  // values[i]: field mapping->fields[i] (enums: enumerator index)
  std::vector<bool> validity;  // validity[i]: field mapping->validity[i]
  double timestamp = 0.0;      // of the publishing frame [s]
  std::string error;           // not empty: a value its field cannot hold; not to be published
};

// Keeps the latest value of every mapped signal; a frame of a topic's publish_on message
// completes that topic's sample. Messages not seen within 2.5 cycle times (GenMsgCycleTime) make
// the fields they feed invalid. Holds one sample per receive mapping: nothing is allocated per
// frame once every signal has been seen.
class SensorAssembler {
 public:
  explicit SensorAssembler(const GatewayMapping& mapping);

  // A frame that decoded and passed its checks; appends the samples it completes, which stay
  // valid until the next call.
  void on_frame(const DbcMessage& message, const std::vector<DecodedSignal>& signals, double now,
                std::vector<const TopicSample*>& completed);
  // Messages of the mapping overdue at `now`: "IMU_Accel" etc.
  std::vector<std::string> overdue(double now) const;

 private:
  bool fresh(const DbcMessage* message, double now) const;
  void assemble(TopicSample& sample, double now);

  const GatewayMapping& mapping_;
  std::vector<TopicSample> samples_;  // per mapping_.receive
  std::map<const DbcSignal*, DecodedSignal> latest_;
  std::map<const DbcMessage*, double> last_seen_;  // [s]
};

// Fills frame id, length and payload (not the E2E signals) from values[i] for mapping.signals[i]
// (in the field's terms: enums as enumerator index, booleans 0/1). Numbers are clamped into
// their signal's DBC range (the HMI must still get the frame when, say, the time to the event
// exceeds what the signal carries). False with `error` for NaN or an enumerator the mapping has
// no DBC value for.
bool encode_transmit(const TransmitMapping& mapping, const std::vector<double>& values,
                     CanFrame& frame, std::string& error);

}  // namespace aras::gateway
