// Test helper process: fusion's output for a vehicle moving in a straight line in the map frame,
// aras/state/vehicle at 100 Hz. Stand-in input for the road node's multi-process tests only.
//   state_feeder --x X --y Y --yaw RAD --speed MPS
#include <cmath>
#include <cstdio>
#include <string>

#include "aras/msg/statePubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"

int main(int argc, char** argv) {
  double x = 0.0, y = 0.0, yaw = 0.0, speed = 20.0;  // [m], [m], [rad], [m/s]
  const auto app = aras::runtime::make_cli(
      "state_feeder", "usage: state_feeder [--x X] [--y Y] [--yaw RAD] [--speed MPS]");
  app->add_option("--x", x, "start, map frame east [m]")->check(aras::runtime::any_number());
  app->add_option("--y", y, "start, map frame north [m]")->check(aras::runtime::any_number());
  app->add_option("--yaw", yaw, "heading from east [rad]")->check(aras::runtime::any_number());
  app->add_option("--speed", speed, "[m/s]")->check(aras::runtime::any_number());
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    aras::runtime::Node node(aras::runtime::load_node_options(
        aras::runtime::ConfigNode::from_string("", "(defaults)"), "state_feeder"));
    auto& writer = node.advertise(aras::bus::kVehicleState);
    const std::uint64_t start = aras::runtime::monotonic_ns();
    aras::msg::VehicleState state;
    state.valid(true);
    state.yaw(yaw);
    state.speed(speed);
    node.every(0.01, [&] {
      const double d =
          speed *
          aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns() - start));
      state.x(x + d * std::cos(yaw));
      state.y(y + d * std::sin(yaw));
      writer.publish(state);
    });
    return node.spin();
  });
}
