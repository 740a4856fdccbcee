// aras-gateway: the CAN/DDS gateway node.
//   aras-gateway --config FILE [--can URL] [--dbc FILE] [--record FILE] [--set KEY=VALUE]...
//   aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]
// Node mode: the gateway core (aras/gateway/gateway.hpp) turns frames into samples of the topics
// config/can/gateway.yaml maps, and samples of its transmit topics into protected frames; this
// file only copies those samples into and out of their IDL types, field by field through the
// tables generated from idl/ (aras/bus/fields.hpp), and wires topics and timers.
#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "aras/bus/fields.hpp"
#include "aras/gateway/can_bus.hpp"
#include "aras/gateway/dbc.hpp"
#include "aras/gateway/gateway.hpp"
#include "aras/gateway/mapping.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/log.hpp"
#include "aras/runtime/node.hpp"
#include "decode.hpp"

namespace {

using namespace aras::gateway;
using aras::runtime::ConfigError;
using aras::runtime::ConfigNode;
using aras::runtime::HealthState;

template <class TopicConstant>
using SampleOf = typename std::decay_t<TopicConstant>::DataType::type;

// A receive mapping's writer: an assembled sample into its IDL type, field by field.
using SensorWriter = std::function<void(const TopicSample&)>;

template <class TopicConstant>
SensorWriter make_sensor_writer(aras::runtime::Node& node, const TopicConstant& topic,
                                const ReceiveMapping& r) {
  using Sample = SampleOf<TopicConstant>;
  auto& writer = node.advertise(topic);
  auto sample = std::make_shared<Sample>();
  return [&writer, sample, &r](const TopicSample& s) {
    const auto& fields = aras::bus::Fields<Sample>::kAll;
    for (std::size_t i = 0; i < r.fields.size(); ++i)
      fields[r.fields[i].field.index].set(*sample, s.values[i]);
    for (std::size_t i = 0; i < r.validity.size(); ++i)
      fields[r.validity[i].field.index].set(*sample, s.validity[i] ? 1.0 : 0.0);
    writer.publish(*sample);
  };
}

// A transmit mapping's reader: each sample's mapped fields out of its IDL type, then on CAN.
template <class TopicConstant>
void subscribe_transmit(aras::runtime::Node& node, const TopicConstant& topic,
                        const TransmitMapping& t, Gateway& gateway) {
  using Sample = SampleOf<TopicConstant>;
  auto values = std::make_shared<std::vector<double>>(t.signals.size());
  node.subscribe(
      topic,
      [&t, &gateway, values](const Sample& sample) {
        const auto& fields = aras::bus::Fields<Sample>::kAll;
        for (std::size_t i = 0; i < t.signals.size(); ++i)
          (*values)[i] = fields[t.signals[i].field.index].get(sample);
        gateway.transmit(
            t, *values,
            aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns())));
      },
      aras::runtime::Node::InputRole::kOptional);
}

constexpr const char* kUsage =
    "usage: aras-gateway [--config FILE] [--can URL] [--dbc FILE] [--record FILE]\n"
    "                    [--set KEY=VALUE]...\n"
    "       aras-gateway --decode --dbc FILE --can URL [--count N] [--timeout S] [--fast]\n"
    "URL: socketcan:IFNAME | udp-multicast://GROUP:PORT | candump:FILE\n"
    "--decode: the bench mode, frames decoded by the DBC as JSON lines, no DDS";

struct Arguments {
  bool decode = false;
  std::string config_file;
  std::string record_file;
  std::vector<std::string> sets;  // config overrides, "section.key=value"
  DecodeArguments frames;         // --dbc, --can (the node's override of its config) and --decode's
};

int node_main(const Arguments& args) {
  const std::string& config_file = args.config_file;
  std::string can_url = args.frames.can_url, dbc_file = args.frames.dbc_file;
  const ConfigNode config = ConfigNode::load_file(config_file);
  for (const std::string& set : args.sets) config.set(set);
  if (dbc_file.empty()) {
    dbc_file = aras::runtime::beside(config_file, config.text("dbc"));
  } else {
    config.skip("dbc");
  }
  if (can_url.empty())
    can_url = config.text("can");
  else
    config.skip("can");
  const Dbc dbc = load_dbc(dbc_file);
  const GatewayMapping mapping = load_mapping(config, dbc);
  const GatewayOptions gateway_options = load_gateway_options(config);
  const aras::runtime::NodeOptions node_options =
      aras::runtime::load_node_options(config, "gateway");
  config.finish();
  for (const std::string& enumerator : unmapped_enumerators(mapping)) {
    aras::runtime::log(aras::runtime::LogLevel::kWarning,
                       config_file + ": transmit: no DBC value for " + enumerator +
                           ": such samples are not sent (counted in health)");
  }

  CanBusOptions bus_options;
  for (const ReceiveMapping& r : mapping.receive) {
    for (const FieldRule& f : r.fields) {
      auto& ids = bus_options.receive_ids;
      const CanIdentifier id{f.source.message->id, f.source.message->extended};
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  }
  const auto bus = open_can_bus(can_url, bus_options);
  std::ofstream record;
  if (!args.record_file.empty()) {
    record.open(args.record_file);
    if (!record) throw ConfigError(args.record_file + ": cannot write the candump record");
  }

  // Before the node: its callbacks hold the gateway, which must outlive them.
  Gateway gateway(dbc, mapping, *bus, record.is_open() ? &record : nullptr, gateway_options);
  aras::runtime::Node node(node_options);
  std::map<const ReceiveMapping*, SensorWriter> writers;
  for (const ReceiveMapping& r : mapping.receive) {
    aras::bus::with_topic(r.topic->name, [&](const auto& topic) {
      writers[&r] = make_sensor_writer(node, topic, r);
    });
  }
  for (const TransmitMapping& t : mapping.transmit) {
    aras::bus::with_topic(t.topic->name,
                          [&](const auto& topic) { subscribe_transmit(node, topic, t, gateway); });
  }

  std::vector<TopicSample> batch;
  std::uint64_t reported_drops = 0;
  node.every(0.002, [&] {
    gateway.take_samples(batch);
    for (const TopicSample& s : batch) writers.at(s.mapping)(s);
    for (const std::uint64_t drops = gateway.drops(); reported_drops < drops; ++reported_drops)
      node.count_drop();
  });
  // The frames themselves, for the recorder: one sample of every frame per 0.1 s.
  aras::runtime::Publisher<aras::msg::CanFramesPubSubType>* frames_writer =
      gateway_options.frame_queue_capacity > 0 ? &node.advertise(aras::bus::kCanFrames) : nullptr;
  std::vector<HandledFrame> handled;
  aras::msg::CanFrames frames;
  if (frames_writer != nullptr) {
    node.every(0.1, [&] {
      frames.dropped(static_cast<std::uint32_t>(gateway.take_frames(handled)));
      frames.frames().resize(handled.size());
      for (std::size_t i = 0; i < handled.size(); ++i) {
        const HandledFrame& h = handled[i];
        aras::msg::CanFrame& f = frames.frames()[i];
        f.stamp_ns(static_cast<std::uint64_t>(h.time * 1e9));
        f.id(h.frame.id);
        f.extended(h.frame.extended);
        f.fd(h.frame.fd);
        f.sent(h.sent);
        f.data().assign(h.frame.data.begin(), h.frame.data.begin() + h.frame.length);
      }
      frames_writer->publish(frames);
    });
  }
  node.every(0.1, [&] {
    const std::string reason = gateway.health(
        aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns())));
    node.set_health(reason.empty() ? HealthState::kOk : HealthState::kDegraded, reason);
    node.set_metric("frames received [-]", static_cast<double>(gateway.frames_received()));
    node.set_metric("frames sent [-]", static_cast<double>(gateway.frames_sent()));
    node.set_metric("frames lost, receive queue full [-]",
                    static_cast<double>(gateway.frames_overflowed()));
  });
  // Lockstep: a step runs once the frames the simulator sent before it are in.
  if (const std::string channel = bus->lockstep_channel(); !channel.empty()) {
    node.lockstep_received(channel, [&gateway] { return gateway.frames_received(); });
    node.lockstep_sent(channel, [&gateway] { return gateway.frames_sent(); });
    gateway.on_each_frame([&node] { node.notify_input(); });
  }
  gateway.start();
  return node.spin();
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
  app->add_option("--set", args.sets, "replace a value of the file (KEY: section.key)")
      ->type_name("KEY=VALUE")
      ->excludes(decode);
  add_decode_options(*app, decode, args.frames);
  return aras::runtime::run_cli(
      *app, argc, argv, [&] { return args.decode ? decode_main(args.frames) : node_main(args); });
}
