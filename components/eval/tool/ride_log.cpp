#include "ride_log.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <algorithm>
#include <exception>
#include <map>

#include "aras/bus/topics.hpp"
#include "aras/mcap/reader.hpp"
#include "aras/msg/cw.h"
#include "aras/msg/health.h"
#include "aras/msg/sensor.h"
#include "aras/msg/sim.h"
#include "aras/msg/state.h"
#include "aras/msg/warning.h"
#include "aras/runtime/user_error.hpp"

namespace aras::eval {

namespace {

namespace msg = aras::msg;

double seconds(const msg::Header& header) { return static_cast<double>(header.stamp_ns()) * 1e-9; }

// One recorded payload (encapsulation + CDR) as its generated type; false when it does not
// decode (truncated, another type, a length it cannot hold).
template <class Sample>
bool decode(const mcap::MessageRecord& m, Sample& out) {
  try {
    eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(reinterpret_cast<const char*>(m.data)),
                                         m.size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    out.deserialize(cdr);
  } catch (const std::exception&) {  // fastcdr's exceptions, and bad_alloc on a wild length
    return false;
  }
  return true;
}

// What each topic the evaluation reads becomes; false: undecodable.
class Decoder {
 public:
  explicit Decoder(Ride& ride) : ride_(ride) {}

  bool add(std::string_view topic, const mcap::MessageRecord& m) {
    if (topic == bus::kVehicleState.name()) return state(m);
    if (topic == bus::kVehicleSensors.name()) return sensors(m);
    if (topic == bus::kWarning.name()) return warning(m);
    if (topic == bus::kPreview.name()) return preview(m);
    if (topic == bus::kSimTruth.name()) return truth(m);
    if (topic == bus::kHealth.name()) return health(m);
    return true;  // recorded, not evaluated
  }

  void finish() {
    const auto by_time = [](const auto& a, const auto& b) { return a.time < b.time; };
    std::stable_sort(ride_.motion.begin(), ride_.motion.end(), by_time);
    std::stable_sort(ride_.rider_inputs.begin(), ride_.rider_inputs.end(), by_time);
    std::stable_sort(ride_.warnings.begin(), ride_.warnings.end(), by_time);
    std::stable_sort(ride_.plans.begin(), ride_.plans.end(), by_time);
    std::stable_sort(ride_.truth.begin(), ride_.truth.end(), by_time);
    for (const auto& [component, inputs] : last_health_)
      ride_.deadlines.insert(ride_.deadlines.end(), inputs.begin(), inputs.end());
  }

 private:
  bool state(const mcap::MessageRecord& m) {
    msg::VehicleState s;
    if (!decode(m, s)) return false;
    if (s.valid()) ride_.motion.push_back({seconds(s.header()), s.speed(), s.accel_x()});
    return true;
  }

  bool sensors(const mcap::MessageRecord& m) {
    msg::VehicleSensors s;
    if (!decode(m, s)) return false;
    if (s.rider_inputs_valid())
      ride_.rider_inputs.push_back({seconds(s.header()), s.throttle(), s.front_brake_pressure()});
    return true;
  }

  bool warning(const mcap::MessageRecord& m) {
    msg::Warning s;
    if (!decode(m, s)) return false;
    const auto function = static_cast<std::size_t>(s.function());
    const auto level = static_cast<int>(s.level());
    if (function >= hmi::kFunctionCount || level < 0 ||
        level > static_cast<int>(msg::WARNING_LEVEL_UNAVAILABLE))
      return false;
    WarningSample w;
    w.time = seconds(s.header());
    // The core's functions and levels follow the IDL's order (idl/warning.idl).
    w.function = static_cast<ArasFunction>(function);
    w.level = static_cast<WarningLevel>(level);
    w.distance_to_event = s.distance_to_event();
    w.time_to_event = s.time_to_event();
    w.reason = s.reason();
    ride_.warnings.push_back(std::move(w));
    return true;
  }

  bool preview(const mcap::MessageRecord& m) {
    msg::PreviewManoeuvre s;
    if (!decode(m, s)) return false;
    PreviewPlan p;
    p.time = seconds(s.header());
    p.status = s.status() == msg::PLAN_STATUS_OK         ? PlanStatus::kOk
               : s.status() == msg::PLAN_STATUS_DEGRADED ? PlanStatus::kDegraded
                                                         : PlanStatus::kFailed;
    p.solve_time = s.solve_time();
    p.iterations = s.iterations();
    p.s = std::move(s.s());
    p.t = std::move(s.t());
    p.u = std::move(s.u());
    p.a_x = std::move(s.a_x());
    p.j_x = std::move(s.j_x());
    p.omega_psi = std::move(s.omega_psi());
    p.phi = std::move(s.phi());
    ride_.plans.push_back(std::move(p));
    return true;
  }

  bool truth(const mcap::MessageRecord& m) {
    msg::SimTruth s;
    if (!decode(m, s)) return false;
    ride_.truth.push_back(
        {seconds(s.header()), s.distance(), s.speed(), s.accel_x(), s.curvature()});
    return true;
  }

  bool health(const mcap::MessageRecord& m) {
    msg::Health s;
    if (!decode(m, s)) return false;
    std::vector<InputDeadlines>& inputs = last_health_[s.component_name()];
    inputs.clear();
    for (const msg::InputStatus& i : s.inputs())
      inputs.push_back(
          {s.component_name(), i.topic(), i.samples(), i.deadline_misses(), i.stale()});
    return true;
  }

  Ride& ride_;
  std::map<std::string, std::vector<InputDeadlines>> last_health_;
};

}  // namespace

Ride read_ride(mcap::Readable& in, const std::string& file) {
  Ride ride;
  ride.file = file;
  Decoder decoder(ride);
  struct Channel {
    std::string topic;
    std::size_t count = 0;   // index into ride.topics
    bool bus = false;        // a topic of this bus
    bool decodable = false;  // and cdr of the topic's own type
  };
  std::map<std::uint16_t, std::string> schema_names;
  std::map<std::uint16_t, Channel> channels;
  mcap::ReadHandlers handlers;
  handlers.schema = [&](const mcap::SchemaRecord& s) { schema_names[s.id] = s.name; };
  handlers.channel = [&](const mcap::ChannelRecord& c) {
    const runtime::TopicInfo* topic = runtime::find_bus_topic(c.topic);
    Channel channel;
    channel.topic = c.topic;
    channel.bus = topic != nullptr;
    channel.decodable =
        channel.bus && c.message_encoding == "cdr" && schema_names[c.schema_id] == topic->type_name;
    channel.count = ride.topics.size();
    ride.topics.push_back({c.topic, 0, 0});
    channels[c.id] = channel;
  };
  handlers.metadata = [&](const mcap::MetadataRecord& m) {
    if (m.name == "ride") ride.metadata = m.metadata;
  };
  handlers.message = [&](const mcap::MessageRecord& m) {
    const auto it = channels.find(m.channel_id);
    if (it == channels.end()) return;  // the reader reports no message before its channel
    TopicCount& count = ride.topics[it->second.count];
    ++count.messages;
    if (!it->second.bus) return;  // another system's topic: kept in the log, not evaluated
    if (!it->second.decodable || !decoder.add(it->second.topic, m)) ++count.undecodable;
  };
  const mcap::ReadResult result = mcap::read_records(in, handlers);
  if (!result.complete && result.end == 0)
    throw runtime::UserError(file + ": not an MCAP file: " + result.error);
  if (!result.complete) ride.read_error = result.error;
  decoder.finish();
  return ride;
}

}  // namespace aras::eval
