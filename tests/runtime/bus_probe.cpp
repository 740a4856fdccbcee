// Test helper process for the runtime's multi-process tests, built on the real node runtime:
//   bus_probe pub [--rate HZ] [--config FILE]   publishes aras/sensor/imu at HZ
//   bus_probe sub [--warnings] [--config FILE]  subscribes to aras/sensor/imu (or aras/warning)
//                                               and prints one JSON line per freshness change
//   bus_probe warn --function NAME              publishes NAME's instance of aras/warning, 10 Hz
//   bus_probe forge --function NAME --as OWNED  a rogue writer: owns OWNED's instance (its DDS
//                                               partition; "" the default one alone) and writes
//                                               NAME's, UNAVAILABLE "forged", 10 Hz, past the
//                                               runtime's guard; exits 1 if DDS refuses the writer
// --component names the node (default probe_MODE[_NAME]), and so its health instance.
// Both exit 2 with a one-line error on a bad configuration, before joining the bus.
#include <cmath>
#include <cstdio>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <string>

#include "aras/msg/sensorPubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/json.hpp"
#include "aras/runtime/node.hpp"

namespace {

using aras::runtime::ConfigNode;
using aras::runtime::InputStatus;
using aras::runtime::Node;

struct Arguments {
  std::string mode;
  double rate = 100.0;  // [Hz]
  std::string config_file;
  bool warnings = false;
  std::string function;  // an ArasFunction enumerator
  std::string owned;     // forge: the instance its writer owns
  std::string component;
};

namespace dds = eprosima::fastdds::dds;

// A writer of aras/warning made with Fast DDS alone, owning `owned`'s partition.
dds::DataWriter* rogue_writer(Node& node, const std::string& owned) {
  dds::DomainParticipant* participant = node.participant();
  dds::TypeSupport type(new aras::msg::WarningPubSubType());
  aras::runtime::without_type_objects(type);
  type.register_type(participant);
  dds::Topic* topic = participant->create_topic(std::string(aras::bus::kWarning.name()),
                                                type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::PublisherQos publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
  publisher_qos.partition().push_back("");
  if (!owned.empty()) publisher_qos.partition().push_back(owned.c_str());
  dds::Publisher* publisher = participant->create_publisher(publisher_qos);
  dds::DataWriterQos qos;
  if (topic == nullptr || publisher == nullptr ||
      publisher->get_datawriter_qos_from_profile(std::string(aras::bus::kWarning.name()), qos) !=
          ReturnCode_t::RETCODE_OK) {
    return nullptr;
  }
  return publisher->create_datawriter(topic, qos);
}

int run(const Arguments& args) {
  const std::string& mode = args.mode;
  const ConfigNode config = args.config_file.empty() ? ConfigNode::from_string("", "(defaults)")
                                                     : ConfigNode::load_file(args.config_file);
  // One component per function: two warn probes are two writers of two instances.
  auto options = aras::runtime::load_node_options(
      config, !args.component.empty()
                  ? args.component
                  : "probe_" + mode + (args.function.empty() ? "" : "_" + args.function));
  config.finish();
  const double rate = args.rate;

  Node node(options);
  aras::msg::Warning warning;
  dds::DataWriter* rogue = nullptr;
  std::uint64_t forged = 0;
  if (mode == "warn" || mode == "forge") {
    bool known = false;
    for (int f = 0; f <= static_cast<int>(aras::msg::ARAS_FUNCTION_LANE_CHANGE_SUPPORT); ++f) {
      warning.function(static_cast<aras::msg::ArasFunction>(f));
      known = known || aras::bus::instance_of(warning) == args.function;
      if (known) break;
    }
    if (!known) throw aras::runtime::UserError("--function: no ArasFunction " + args.function);
    if (mode == "warn") {
      auto& writer = node.advertise(aras::bus::kWarning, warning);
      node.every(0.1, [&] { writer.publish(warning); });
    } else {
      rogue = rogue_writer(node, args.owned);
      if (rogue == nullptr) {
        std::fprintf(stderr, "bus_probe: no writer of aras/warning owning '%s'\n",
                     args.owned.c_str());
        return 1;
      }
      warning.level(aras::msg::WARNING_LEVEL_UNAVAILABLE);
      warning.reason("forged");
      warning.header().source(options.component);
      node.every(0.1, [&] {
        warning.header().stamp_ns(node.now_ns());
        warning.header().sequence_number(++forged);
        rogue->write(&warning);
      });
    }
  } else if (mode == "pub") {
    auto& imu = node.advertise(aras::bus::kImu);
    aras::msg::Imu sample;
    sample.rates_valid(true);
    sample.accel_valid(true);
    node.every(1.0 / rate, [&] {
      const double t =
          aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns()));
      sample.yaw_rate(0.2 * std::sin(t));
      sample.accel_z(9.81);
      imu.publish(sample);
    });
  } else {
    if (args.warnings) {
      node.subscribe(aras::bus::kWarning, nullptr);
    } else {
      node.subscribe(aras::bus::kImu, nullptr);
    }
    node.on_input_change([](const InputStatus& status) {
      const aras::runtime::Json event = {
          {"event", "input"},          {"stamp_ns", aras::runtime::monotonic_ns()},
          {"topic", status.topic},     {"received", status.received},
          {"stale", status.stale},     {"reason", status.reason},
          {"age", status.age},         {"writers", status.writers},
          {"samples", status.samples}, {"silent_instances", status.silent_instances}};
      std::printf("%s\n", aras::runtime::dump_json(event).c_str());
      std::fflush(stdout);
    });
  }
  std::printf("{\"event\":\"ready\",\"stamp_ns\":%llu}\n",
              static_cast<unsigned long long>(aras::runtime::monotonic_ns()));
  std::fflush(stdout);
  const int code = node.spin();
  std::printf("{\"event\":\"stopped\"}\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const auto app = aras::runtime::make_cli(
      "bus_probe",
      "usage: bus_probe pub|sub|warn|forge [--rate HZ] [--warnings] [--function NAME] [--as OWNED]"
      " [--component NAME] [--config FILE]");
  app->add_option("--config", args.config_file, "a node: section (default: none)")
      ->type_name("FILE");
  CLI::App* pub = app->add_subcommand("pub", "publish aras/sensor/imu");
  pub->add_option("--rate", args.rate, "[Hz]")->type_name("HZ")->check(aras::runtime::positive());
  CLI::App* sub = app->add_subcommand("sub", "print the freshness changes of aras/sensor/imu");
  sub->add_flag("--warnings", args.warnings, "of aras/warning instead");
  app->add_option("--component", args.component, "the node's component name")->type_name("NAME");
  CLI::App* warn = app->add_subcommand("warn", "publish an instance of aras/warning");
  warn->add_option("--function", args.function, "its ArasFunction enumerator")
      ->type_name("NAME")
      ->required();
  CLI::App* forge =
      app->add_subcommand("forge", "write one instance of aras/warning, owning another");
  forge->add_option("--function", args.function, "the instance written")
      ->type_name("NAME")
      ->required();
  forge->add_option("--as", args.owned, "the instance owned (\"\": none)")
      ->type_name("OWNED")
      ->required();
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    args.mode = app->get_subcommands().front()->get_name();
    return run(args);
  });
}
