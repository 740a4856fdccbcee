// aras-clock: owns the simulated clock of a run without a simulator of its own (nodes against a
// feeder, tests). Publishes aras/clock step by step; in lockstep waits for every participant's
// ack of each step, and fails naming the one that stopped acknowledging.
//   aras-clock [--step S] [--duration S] [--real-time-factor F] [--no-lockstep]
//              [--participants NAME,NAME...] [--config FILE]
// --real-time-factor 0 (the default) runs as fast as possible. Prints one JSON line at the end:
// steps run, simulated and wall time. Exit 0 at the end of --duration or on SIGTERM, 1 when a
// participant fails, 2 on a bad argument.
#include <cstdio>
#include <string>
#include <vector>

#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"

namespace {

constexpr const char* kUsage =
    "usage: aras-clock [--step S] [--duration S] [--real-time-factor F] [--no-lockstep]\n"
    "                  [--participants NAME,NAME...] [--config FILE]";

int run(const aras::runtime::ClockOwnerOptions& owner, const std::string& config_file) {
  const auto config = config_file.empty() ? aras::runtime::ConfigNode::from_string("", "(defaults)")
                                          : aras::runtime::ConfigNode::load_file(config_file);
  const auto options = aras::runtime::load_node_options(config, "clock");
  config.finish();

  aras::runtime::Node node(options, owner);
  std::uint64_t steps = 0;
  node.every(owner.step, [&] { ++steps; });
  const std::uint64_t wall_start = aras::runtime::monotonic_ns();
  const int code = node.spin();
  std::printf("{\"event\":\"end\",\"steps\":%llu,\"sim_time\":%.6f,\"wall_time\":%.3f}\n",
              static_cast<unsigned long long>(steps), node.now(),
              aras::runtime::ns_to_s(
                  static_cast<std::int64_t>(aras::runtime::monotonic_ns() - wall_start)));
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using aras::runtime::number_in;
  aras::runtime::ClockOwnerOptions owner;
  std::string config_file;
  const auto app = aras::runtime::make_cli("aras-clock", kUsage);
  app->add_option("--step", owner.step, "simulated time per step [s]")
      ->type_name("S")
      ->check(number_in(1e-6, 10.0));
  app->add_option("--duration", owner.duration, "simulated time to run, 0 = until SIGTERM [s]")
      ->type_name("S")
      ->check(number_in(0.0, 1e7));
  app->add_option("--real-time-factor", owner.real_time_factor,
                  "simulated over wall time, 0 = as fast as possible")
      ->type_name("F")
      ->check(number_in(0.0, 1000.0));
  app->add_flag_callback(
      "--no-lockstep", [&] { owner.lockstep = false; },
      "publish steps without waiting for acknowledgements");
  app->add_option("--participants", owner.participants,
                  "lockstep: the components to wait for before the first step")
      ->type_name("NAME,NAME...")
      ->delimiter(',');
  app->add_option("--config", config_file, "a node: section (default: none)")->type_name("FILE");
  return aras::runtime::run_cli(*app, argc, argv, [&] { return run(owner, config_file); });
}
