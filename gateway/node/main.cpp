// aras-gateway: the CAN/DDS gateway node.
//   aras-gateway --config FILE [--can URL] [--dbc FILE] [--record FILE]
//   aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]
// Node mode: frames of the mapped messages are decoded (DBC), E2E-checked and range-checked,
// assembled into aras/sensor/{imu,gnss,vehicle,radar} samples (config/can/gateway.yaml), and
// aras/warning and aras/hmi/command samples are encoded back into ARAS_Warning and HMI_Command
// frames with counter and CRC. Bad frames are dropped and counted in aras/health.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/candump.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/e2e.hpp"
#include "aras/gateway/frame_check.hpp"
#include "aras/gateway/mapping.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/msg/hmiPubSubTypes.h"
#include "aras/msg/sensorPubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"
#include "decode.hpp"

namespace {

using namespace aras::gateway;
using aras::runtime::ConfigError;
using aras::runtime::ConfigNode;
using aras::runtime::HealthState;

// IDL field setters and getters by name: the only place that knows the IDL structs' fields.
template <class T>
using Setters = std::map<std::string, std::function<void(T&, double)>>;

const Setters<aras::msg::Imu> kImu = {
    {"roll_rate", [](auto& m, double v) { m.roll_rate(v); }},
    {"pitch_rate", [](auto& m, double v) { m.pitch_rate(v); }},
    {"yaw_rate", [](auto& m, double v) { m.yaw_rate(v); }},
    {"accel_x", [](auto& m, double v) { m.accel_x(v); }},
    {"accel_y", [](auto& m, double v) { m.accel_y(v); }},
    {"accel_z", [](auto& m, double v) { m.accel_z(v); }},
    {"rates_valid", [](auto& m, double v) { m.rates_valid(v != 0.0); }},
    {"accel_valid", [](auto& m, double v) { m.accel_valid(v != 0.0); }},
};
const Setters<aras::msg::Gnss> kGnss = {
    {"latitude_deg", [](auto& m, double v) { m.latitude_deg(v); }},
    {"longitude_deg", [](auto& m, double v) { m.longitude_deg(v); }},
    {"altitude", [](auto& m, double v) { m.altitude(v); }},
    {"speed", [](auto& m, double v) { m.speed(v); }},
    {"course", [](auto& m, double v) { m.course(v); }},
    {"fix_type",
     [](auto& m, double v) {
       m.fix_type(static_cast<aras::msg::GnssFixType>(std::clamp(static_cast<int>(v), 0, 6)));
     }},
    {"satellites", [](auto& m, double v) { m.satellites(static_cast<std::uint16_t>(v)); }},
    {"horizontal_accuracy", [](auto& m, double v) { m.horizontal_accuracy(v); }},
    {"valid", [](auto& m, double v) { m.valid(v != 0.0); }},
};
const Setters<aras::msg::VehicleSensors> kVehicle = {
    {"front_wheel_speed", [](auto& m, double v) { m.front_wheel_speed(v); }},
    {"rear_wheel_speed", [](auto& m, double v) { m.rear_wheel_speed(v); }},
    {"speedometer", [](auto& m, double v) { m.speedometer(v); }},
    {"abs_active", [](auto& m, double v) { m.abs_active(v != 0.0); }},
    {"wheel_speeds_valid", [](auto& m, double v) { m.wheel_speeds_valid(v != 0.0); }},
    {"throttle", [](auto& m, double v) { m.throttle(v); }},
    {"front_brake_pressure", [](auto& m, double v) { m.front_brake_pressure(v); }},
    {"rear_brake_pressure", [](auto& m, double v) { m.rear_brake_pressure(v); }},
    {"brake_switch", [](auto& m, double v) { m.brake_switch(v != 0.0); }},
    {"gear", [](auto& m, double v) { m.gear(static_cast<std::uint8_t>(v)); }},
    {"engine_speed", [](auto& m, double v) { m.engine_speed(v); }},
    {"rider_inputs_valid", [](auto& m, double v) { m.rider_inputs_valid(v != 0.0); }},
};
const Setters<aras::msg::Radar> kRadar = {
    {"range", [](auto& m, double v) { m.range(v); }},
    {"range_rate", [](auto& m, double v) { m.range_rate(v); }},
    {"azimuth", [](auto& m, double v) { m.azimuth(v); }},
    {"target_valid", [](auto& m, double v) { m.target_valid(v != 0.0); }},
    {"valid", [](auto& m, double v) { m.valid(v != 0.0); }},
};

template <class T>
void check_fields(const ReceiveMapping& r, const Setters<T>& setters, const std::string& file) {
  for (const FieldRule& f : r.fields) {
    if (!setters.count(f.field))
      throw ConfigError(file + ": receive." + r.topic + ".fields." + f.field +
                        ": not a field of the topic");
  }
  for (const ValidityRule& v : r.validity) {
    if (!setters.count(v.field))
      throw ConfigError(file + ": receive." + r.topic + ".validity." + v.field +
                        ": not a field of the topic");
  }
}

// One topic writer fed by assembled samples.
struct SensorTopic {
  std::function<void(const TopicSample&)> publish;
};

template <class PubSubType>
SensorTopic make_sensor_topic(aras::runtime::Node& node,
                              const aras::runtime::Topic<PubSubType>& topic,
                              const ReceiveMapping& r,
                              const Setters<typename PubSubType::type>& setters,
                              const std::string& file) {
  check_fields(r, setters, file);
  auto& writer = node.advertise(topic);
  auto sample = std::make_shared<typename PubSubType::type>();
  return {[&writer, sample, &setters](const TopicSample& s) {
    for (const auto& [field, value] : s.values) setters.at(field)(*sample, value);
    for (const auto& [field, valid] : s.validity) setters.at(field)(*sample, valid ? 1.0 : 0.0);
    writer.publish(*sample);
  }};
}

std::map<std::string, FieldValue> warning_fields(const aras::msg::Warning& w) {
  static const char* functions[] = {"ARAS_FUNCTION_CURVE_WARNING", "ARAS_FUNCTION_SPEED_ALERT",
                                    "ARAS_FUNCTION_FRONTAL_COLLISION_WARNING",
                                    "ARAS_FUNCTION_INTERSECTION_SUPPORT",
                                    "ARAS_FUNCTION_LANE_CHANGE_SUPPORT"};
  static const char* levels[] = {"WARNING_LEVEL_NONE", "WARNING_LEVEL_CAUTIONARY",
                                 "WARNING_LEVEL_IMMINENT", "WARNING_LEVEL_UNAVAILABLE"};
  return {{"function", std::string(functions[std::min<unsigned>(w.function(), 4)])},
          {"level", std::string(levels[std::min<unsigned>(w.level(), 3)])},
          {"risk_index", w.risk_index()},
          {"distance_to_event", std::max(0.0, w.distance_to_event())},
          {"time_to_event", std::max(0.0, w.time_to_event())},
          {"recommended_accel", w.recommended_accel()}};
}

std::map<std::string, FieldValue> hmi_fields(const aras::msg::HmiCommand& c) {
  static const char* icons[] = {"HMI_ICON_OFF", "HMI_ICON_CURVE_AHEAD", "HMI_ICON_SPEED_LIMIT",
                                "HMI_ICON_FRONTAL_COLLISION", "HMI_ICON_SYSTEM_UNAVAILABLE"};
  static const char* colours[] = {"HMI_COLOUR_NONE", "HMI_COLOUR_ORANGE", "HMI_COLOUR_RED"};
  return {{"icon", std::string(icons[std::min<unsigned>(c.icon(), 4)])},
          {"colour", std::string(colours[std::min<unsigned>(c.colour(), 2)])},
          {"blink", c.blink() ? 1.0 : 0.0},
          {"throttle_haptic", c.throttle_haptic()},
          {"glove_vibration", c.glove_vibration()},
          {"helmet_vibration", c.helmet_vibration()}};
}

constexpr const char* kUsage =
    "usage: aras-gateway [--config FILE] [--can URL] [--dbc FILE] [--record FILE]\n"
    "       aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]\n"
    "URL: socketcan:IFNAME | udp-multicast://GROUP:PORT | candump:FILE\n"
    "--decode: the bench mode, frames decoded by the DBC as JSON lines, no DDS";

struct Arguments {
  bool decode = false;
  std::string config_file;
  std::string record_file;
  DecodeArguments frames;  // --dbc, --can (the node's override of its config) and --decode's
};

int node_main(const Arguments& args) {
  const std::string& config_file = args.config_file;
  std::string can_url = args.frames.can_url, dbc_file = args.frames.dbc_file;
  const std::string& record_file = args.record_file;
  const ConfigNode config = ConfigNode::load_file(config_file);
  const std::string dir = config_file.substr(0, config_file.find_last_of('/') + 1);
  if (dbc_file.empty()) {
    dbc_file = config.text("dbc");
    if (!dbc_file.empty() && dbc_file[0] != '/') dbc_file = dir + dbc_file;
  } else {
    config.skip("dbc");
  }
  if (can_url.empty())
    can_url = config.text("can");
  else
    config.skip("can");
  const Dbc dbc = load_dbc(dbc_file);
  const GatewayMapping mapping = load_mapping(config, dbc);
  const aras::runtime::NodeOptions node_options =
      aras::runtime::load_node_options(config, "gateway");
  config.finish();

  CanBusOptions bus_options;
  for (const ReceiveMapping& r : mapping.receive) {
    for (const FieldRule& f : r.fields) {
      auto& ids = bus_options.receive_ids;
      if (std::find(ids.begin(), ids.end(), f.source.message->id) == ids.end()) {
        ids.push_back(f.source.message->id);
      }
    }
  }
  const auto bus = open_can_bus(can_url, bus_options);
  std::ofstream record;
  if (!record_file.empty()) {
    record.open(record_file);
    if (!record) throw ConfigError(record_file + ": cannot write the candump record");
  }

  aras::runtime::Node node(node_options);
  std::map<std::string, SensorTopic> topics;
  for (const ReceiveMapping& r : mapping.receive) {
    if (r.topic == aras::bus::kImu.name())
      topics[r.topic] = make_sensor_topic(node, aras::bus::kImu, r, kImu, config_file);
    else if (r.topic == aras::bus::kGnss.name())
      topics[r.topic] = make_sensor_topic(node, aras::bus::kGnss, r, kGnss, config_file);
    else if (r.topic == aras::bus::kVehicleSensors.name())
      topics[r.topic] =
          make_sensor_topic(node, aras::bus::kVehicleSensors, r, kVehicle, config_file);
    else if (r.topic == aras::bus::kRadar.name())
      topics[r.topic] = make_sensor_topic(node, aras::bus::kRadar, r, kRadar, config_file);
    else
      throw ConfigError(config_file + ": receive." + r.topic + ": not a sensor topic of the bus");
  }

  // Receive thread: frames in, checked and assembled samples out to the node thread.
  std::mutex mutex;
  std::deque<TopicSample> ready;
  std::atomic<std::uint64_t> drops{0};
  std::atomic<bool> running{true};
  std::map<std::string, std::uint64_t> drops_by_reason;
  SensorAssembler assembler(mapping);
  std::thread receiver([&] {
    E2eChecker checker;
    std::vector<DecodedSignal> decoded;
    std::vector<TopicSample> samples;
    while (running.load()) {
      CanFrame frame;
      if (!bus->receive(frame, 100)) {
        if (bus->end_of_input()) break;
        continue;
      }
      if (record.is_open()) record << format_candump_line(frame) << '\n';
      const FrameCheck check = check_frame(dbc, frame, checker, decoded);
      const DbcMessage* message = check.message;
      // Our own transmissions looped back by multicast decode like any frame and feed no topic.
      const std::string reason = check.error.empty() || message == nullptr
                                     ? check.error
                                     : message->name + ": " + check.error;
      if (!reason.empty()) {
        ++drops;
        std::lock_guard<std::mutex> lock(mutex);
        ++drops_by_reason[reason];
        continue;
      }
      samples.clear();
      const double now =
          aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns()));
      std::lock_guard<std::mutex> lock(mutex);  // the assembler is shared with the health check
      assembler.on_frame(*message, decoded, now, samples);
      for (auto& s : samples) ready.push_back(std::move(s));
    }
  });

  // Transmit: bus topics encoded, protected and sent.
  E2eProtector protector;
  std::uint64_t send_failures = 0;
  auto transmit = [&](const std::string& topic, const std::map<std::string, FieldValue>& fields) {
    for (const TransmitMapping& t : mapping.transmit) {
      if (t.topic != topic) continue;
      CanFrame frame;
      std::string error;
      if (!encode_transmit(t, fields, frame, error)) {
        ++send_failures;
        node.set_health(HealthState::kDegraded, error);
        continue;
      }
      if (const auto e2e = e2e_signals(*t.message)) protector.protect(*t.message, *e2e, frame);
      if (!bus->send(frame)) {
        ++send_failures;
        node.set_health(HealthState::kDegraded, bus->last_error());
      }
    }
  };
  node.subscribe(
      aras::bus::kWarning,
      [&](const aras::msg::Warning& w) { transmit("aras/warning", warning_fields(w)); },
      aras::runtime::Node::InputRole::kOptional);
  node.subscribe(
      aras::bus::kHmiCommand,
      [&](const aras::msg::HmiCommand& c) { transmit("aras/hmi/command", hmi_fields(c)); },
      aras::runtime::Node::InputRole::kOptional);

  std::uint64_t reported_drops = 0;
  node.every(0.002, [&] {
    std::deque<TopicSample> batch;
    {
      std::lock_guard<std::mutex> lock(mutex);
      batch.swap(ready);
    }
    for (const TopicSample& s : batch) topics.at(s.mapping->topic).publish(s);
    for (; reported_drops < drops.load(); ++reported_drops) node.count_drop();
  });
  // Health: late messages, and the frames dropped in the last second per message and reason.
  std::map<std::string, std::uint64_t> dropped_before;
  std::uint64_t health_ticks = 0;
  std::string recent_drops;
  node.every(0.1, [&] {
    const double now =
        aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns()));
    std::vector<std::string> late;
    {
      std::lock_guard<std::mutex> lock(mutex);
      late = assembler.overdue(now);
      if (++health_ticks % 10 == 0) {
        recent_drops.clear();
        for (const auto& [why, total] : drops_by_reason) {
          const std::uint64_t fresh = total - dropped_before[why];
          if (fresh > 0)
            recent_drops += (recent_drops.empty() ? "" : "; ") + why + " x" + std::to_string(fresh);
          dropped_before[why] = total;
        }
      }
    }
    std::string reason;
    for (const auto& name : late) reason += (reason.empty() ? "no recent frame: " : ", ") + name;
    if (!recent_drops.empty())
      reason += (reason.empty() ? "dropped in the last second: " : "; dropped: ") + recent_drops;
    if (bus->end_of_input()) reason = "CAN replay finished";
    node.set_health(reason.empty() ? HealthState::kOk : HealthState::kDegraded, reason);
  });
  const int code = node.spin();
  running.store(false);
  receiver.join();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const auto app = aras::runtime::make_cli("aras-gateway", kUsage);
  CLI::Option* decode = app->add_flag("--decode", args.decode, "the bench mode (see above)");
  aras::runtime::add_config_option(*app, args.config_file, "can/gateway.yaml")->excludes(decode);
  app->add_option("--can", args.frames.can_url, "CAN interface (default: the config's can)")
      ->type_name("URL");
  app->add_option("--dbc", args.frames.dbc_file, "CAN database (default: the config's dbc)")
      ->type_name("FILE");
  app->add_option("--record", args.record_file, "write every frame received to FILE (candump)")
      ->type_name("FILE")
      ->excludes(decode);
  add_decode_options(*app, decode, args.frames);
  return aras::runtime::run_cli(
      *app, argc, argv, [&] { return args.decode ? decode_main(args.frames) : node_main(args); });
}
