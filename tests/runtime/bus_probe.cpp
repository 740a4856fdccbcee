// Test helper process for the runtime's multi-process tests, built on the real node runtime:
//   bus_probe pub [--rate HZ] [--config FILE]   publishes aras/sensor/imu at HZ
//   bus_probe sub [--config FILE]               subscribes to aras/sensor/imu and prints one JSON
//                                               line per freshness change of that input
// Both exit 2 with a one-line error on a bad configuration, before joining the bus.
#include <cmath>
#include <cstdio>
#include <string>

#include "aras/msg/sensorPubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"

namespace {

using aras::runtime::ConfigNode;
using aras::runtime::InputStatus;
using aras::runtime::Node;

int run(const std::string& mode, double rate, const std::string& config_file) {
  const ConfigNode config = config_file.empty() ? ConfigNode::from_string("", "(defaults)")
                                                : ConfigNode::load_file(config_file);
  auto options = aras::runtime::load_node_options(config, "probe_" + mode);
  config.finish();

  Node node(options);
  if (mode == "pub") {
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
    node.subscribe(aras::bus::kImu, nullptr);
    node.on_input_change([](const InputStatus& status) {
      std::printf(
          "{\"event\":\"input\",\"stamp_ns\":%llu,\"topic\":\"%s\",\"received\":%s,"
          "\"stale\":%s,\"reason\":\"%s\",\"age\":%.6f,\"writers\":%u,\"samples\":%llu}\n",
          static_cast<unsigned long long>(aras::runtime::monotonic_ns()), status.topic.c_str(),
          status.received ? "true" : "false", status.stale ? "true" : "false",
          status.reason.c_str(), status.age, status.writers,
          static_cast<unsigned long long>(status.samples));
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
  double rate = 100.0;  // [Hz]
  std::string config_file;
  const auto app =
      aras::runtime::make_cli("bus_probe", "usage: bus_probe pub|sub [--rate HZ] [--config FILE]");
  app->add_option("--config", config_file, "a node: section (default: none)")->type_name("FILE");
  CLI::App* pub = app->add_subcommand("pub", "publish aras/sensor/imu");
  pub->add_option("--rate", rate, "[Hz]")->type_name("HZ")->check(aras::runtime::positive());
  app->add_subcommand("sub", "print the freshness changes of aras/sensor/imu");
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    return run(app->get_subcommands().front()->get_name(), rate, config_file);
  });
}
