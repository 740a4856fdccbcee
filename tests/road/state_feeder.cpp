// Test helper process: fusion's output for a vehicle moving in a straight line in the map frame,
// aras/state/vehicle at 100 Hz. Stand-in input for the road node's multi-process tests only.
//   state_feeder --x X --y Y --yaw RAD --speed MPS
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "aras/msg/statePubSubTypes.h"
#include "aras/runtime/node.hpp"

int main(int argc, char** argv) {
  double x = 0.0, y = 0.0, yaw = 0.0, speed = 20.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    const double value = std::atof(argv[i + 1]);
    if (arg == "--x")
      x = value;
    else if (arg == "--y")
      y = value;
    else if (arg == "--yaw")
      yaw = value;
    else if (arg == "--speed")
      speed = value;
    else {
      std::fprintf(stderr, "state_feeder: unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  try {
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
      state.header().stamp_ns(0);
      state.x(x + d * std::cos(yaw));
      state.y(y + d * std::sin(yaw));
      writer.publish(state);
    });
    return node.spin();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "state_feeder: %s\n", e.what());
    return 1;
  }
}
