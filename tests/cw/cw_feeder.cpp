// Test helper process: a rider holding a constant speed along a synthetic road with one curve,
// published as fusion and the digital road would: aras/state/vehicle at 100 Hz and
// aras/road/ahead at 10 Hz. Stand-in inputs for the cw node's multi-process test only. It also
// records what the node answers, one JSON line per aras/warning and aras/cw/preview sample, so
// that a lockstep run is judged on every sample.
//   cw_feeder [--speed MPS] [--distance M] [--radius M]   (distance: start before the curve)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "aras/msg/cwPubSubTypes.h"
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/json.hpp"
#include "aras/runtime/node.hpp"
#include "aras/vehicle/vehicle_model.hpp"
#include "synthetic_road.hpp"

int main(int argc, char** argv) {
  double speed = 25.0;
  double distance = 250.0;
  double radius = 50.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    const double value = std::atof(argv[i + 1]);
    if (arg == "--speed")
      speed = value;
    else if (arg == "--distance")
      distance = value;
    else if (arg == "--radius")
      radius = value;
    else {
      std::fprintf(stderr, "cw_feeder: unknown argument %s\n", arg.c_str());
      return 2;
    }
  }
  try {
    aras::cw::testing::SyntheticRoad road;
    road.curves.push_back(aras::cw::testing::Curve{distance, radius, 60.0, 20.0});
    aras::runtime::NodeOptions options = aras::runtime::load_node_options(
        aras::runtime::ConfigNode::from_string("", "(defaults)"), "cw_feeder");
    aras::runtime::Node node(options);
    auto& state_writer = node.advertise(aras::bus::kVehicleState);
    auto& road_writer = node.advertise(aras::bus::kRoadAhead);
    const aras::vehicle::VehicleParameters vehicle;
    const double start = node.now();  // simulated time: 0, the first step's
    auto position = [&] { return speed * (node.now() - start); };
    node.subscribe(
        aras::bus::kWarning,
        [&](const aras::msg::Warning& w) {
          const aras::runtime::Json line = {{"topic", "aras/warning"},
                                            {"t", node.now()},
                                            {"stamp_ns", w.header().stamp_ns()},
                                            {"level", static_cast<int>(w.level())},
                                            {"function", static_cast<int>(w.function())},
                                            {"distance_to_event", w.distance_to_event()},
                                            {"time_to_event", w.time_to_event()},
                                            {"recommended_accel", w.recommended_accel()},
                                            {"reason", w.reason()},
                                            {"rider_to_curve", distance - position()}};
          std::printf("%s\n", aras::runtime::dump_json(line).c_str());
          std::fflush(stdout);
        },
        aras::runtime::Node::InputRole::kOptional);
    node.subscribe(
        aras::bus::kPreview,
        [&](const aras::msg::PreviewManoeuvre& p) {
          std::printf(
              "{\"topic\":\"aras/cw/preview\",\"t\":%.3f,\"status\":%d,\"nodes\":%zu,"
              "\"stamp_ns\":%llu,\"state_stamp_ns\":%llu}\n",
              node.now(), static_cast<int>(p.status()), p.s().size(),
              static_cast<unsigned long long>(p.header().stamp_ns()),
              static_cast<unsigned long long>(p.state_stamp_ns()));
          std::fflush(stdout);
        },
        aras::runtime::Node::InputRole::kOptional);
    aras::msg::VehicleState state;
    state.valid(true);
    node.every(0.01, [&] {
      const double s = position();
      state.speed(speed);
      state.yaw_rate(speed * road.followed_curvature(s, speed));
      state.roll(aras::vehicle::steady_turn_roll(vehicle, speed, state.yaw_rate()));
      state_writer.publish(state);
    });
    aras::msg::RoadAhead ahead;
    node.every(0.1, [&] {
      const aras::cw::RoadAhead sampled = road.ahead(position(), 400.0, 1.0);
      ahead.valid(true);
      ahead.road_id("synthetic");
      ahead.lane_id(-1);
      ahead.s(sampled.s);
      ahead.sample_spacing(sampled.spacing);
      ahead.kappa(sampled.kappa);
      ahead.b_left(sampled.b_left);
      ahead.b_right(sampled.b_right);
      ahead.speed_limit(std::vector<double>(sampled.kappa.size(), 0.0));
      ahead.distance_to_next_curve(sampled.distance_to_next_curve);
      road_writer.publish(ahead);
    });
    return node.spin();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cw_feeder: %s\n", e.what());
    return 1;
  }
}
