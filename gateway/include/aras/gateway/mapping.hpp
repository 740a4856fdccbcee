// The vehicle-specific part of the gateway, from config/can/gateway.yaml: which DBC signals fill
// which fields of which bus topic, which status bits make a field invalid, and which topic
// fields are encoded into which transmitted message. Plus the two pieces of logic around it:
// assembling topic samples from decoded frames, and encoding a topic sample into a frame.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/runtime/config.hpp"

namespace aras::gateway {

struct SignalRef {
  const DbcMessage* message = nullptr;
  const DbcSignal* signal = nullptr;
};

struct FieldRule {
  std::string field;  // IDL field name
  SignalRef source;
  double scale = 1.0;  // physical value * scale = field value (SI)
  int bit = -1;        // >= 0: the field is this bit of the raw value (0 or 1)
};

struct ValidityRule {
  std::string field;  // IDL boolean field
  SignalRef source;
  std::uint64_t fault_mask = 0;  // invalid while raw & fault_mask != 0
  bool at_least = false;         // else: invalid while the physical value < minimum
  double minimum = 0.0;
};

struct ReceiveMapping {
  std::string topic;
  const DbcMessage* publish_on = nullptr;
  std::vector<FieldRule> fields;
  std::vector<ValidityRule> validity;
};

struct TransmitRule {
  const DbcSignal* signal = nullptr;
  std::string field;
  double scale = 1.0;
  std::map<std::string, std::int64_t> values;  // enum field: IDL name -> DBC raw value
};

struct TransmitMapping {
  std::string topic;
  const DbcMessage* message = nullptr;
  std::vector<TransmitRule> signals;
};

struct GatewayMapping {
  std::vector<ReceiveMapping> receive;
  std::vector<TransmitMapping> transmit;
};

// Reads the `receive` and `transmit` sections; every message and signal must exist in `dbc`.
GatewayMapping load_mapping(const runtime::ConfigNode& config, const Dbc& dbc);

// A topic sample as field name -> value, before the node writes it into its IDL type.
struct TopicSample {
  const ReceiveMapping* mapping = nullptr;
  std::map<std::string, double> values;
  std::map<std::string, bool> validity;
  double timestamp = 0.0;  // of the publishing frame [s]
};

// Keeps the latest value of every mapped signal; a frame of a topic's publish_on message yields
// that topic's sample. Messages not seen within 2.5 cycle times (GenMsgCycleTime) make the fields
// they feed invalid.
class SensorAssembler {
 public:
  explicit SensorAssembler(const GatewayMapping& mapping) : mapping_(mapping) {}

  // A frame that decoded and passed its checks; appends the samples it completes.
  void on_frame(const DbcMessage& message, const std::vector<DecodedSignal>& signals, double now,
                std::vector<TopicSample>& out);
  // Messages of the mapping overdue at `now`: "IMU_Accel" etc.
  std::vector<std::string> overdue(double now) const;

 private:
  bool fresh(const DbcMessage* message, double now) const;

  const GatewayMapping& mapping_;
  std::map<const DbcSignal*, DecodedSignal> latest_;
  std::map<const DbcMessage*, double> last_seen_;  // [s]
};

// A field value of a transmitted topic: a number or an enumerator's name.
using FieldValue = std::variant<double, std::string>;

// Fills frame id, length and payload (not the E2E signals); false with `error` on a value that
// does not fit its signal or an enumerator the mapping does not know.
bool encode_transmit(const TransmitMapping& mapping,
                     const std::map<std::string, FieldValue>& fields, CanFrame& frame,
                     std::string& error);

}  // namespace aras::gateway
