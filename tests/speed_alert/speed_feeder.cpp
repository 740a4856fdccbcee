// Test helper process: a rider holding a constant speed on a straight road whose legal limit drops
// from --limit to --lower-limit --zone-start metres after the start, published as fusion and the
// digital road would: aras/state/vehicle at 100 Hz, aras/road/ahead (400 m every metre) at 10 Hz.
// It prints every aras/warning it receives as one JSON line, so that a lockstep run is judged on
// every sample. Stand-in inputs for the speed alert's multi-process test only.
//   speed_feeder [--speed MPS] [--limit MPS] [--lower-limit MPS] [--zone-start M]
#include <cstdint>
#include <cstdio>
#include <vector>

#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/json.hpp"
#include "aras/runtime/node.hpp"

int main(int argc, char** argv) {
  double speed = 100.0 / 3.6;       // [m/s]
  double limit = 100.0 / 3.6;       // before the zone [m/s]
  double lower_limit = 50.0 / 3.6;  // from the zone on [m/s]
  double zone_start = 300.0;        // from the start [m]
  constexpr int kSamples = 401;     // 400 m of road ahead [-]
  constexpr double kSpacing = 1.0;  // [m]
  const auto app = aras::runtime::make_cli(
      "speed_feeder",
      "usage: speed_feeder [--speed MPS] [--limit MPS] [--lower-limit MPS] [--zone-start M]");
  app->add_option("--speed", speed, "[m/s]")->check(aras::runtime::number_in(0.0, 100.0));
  app->add_option("--limit", limit, "before the zone [m/s]")->check(aras::runtime::positive());
  app->add_option("--lower-limit", lower_limit, "from the zone on [m/s]")
      ->check(aras::runtime::positive());
  app->add_option("--zone-start", zone_start, "from the start [m]")
      ->check(aras::runtime::any_number());
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    aras::runtime::Node node(aras::runtime::load_node_options(
        aras::runtime::ConfigNode::from_string("", "(defaults)"), "speed_feeder"));
    auto& state_writer = node.advertise(aras::bus::kVehicleState);
    auto& road_writer = node.advertise(aras::bus::kRoadAhead);
    const double start = node.now();  // simulated time: 0, the first step's
    auto position = [&] { return speed * (node.now() - start); };

    node.subscribe(
        aras::bus::kWarning,
        [&](const aras::msg::Warning& w) {
          const aras::runtime::Json json = {{"t", node.now()},
                                            {"position", position()},
                                            {"function", static_cast<int>(w.function())},
                                            {"level", static_cast<int>(w.level())},
                                            {"risk_index", w.risk_index()},
                                            {"distance_to_event", w.distance_to_event()},
                                            {"time_to_event", w.time_to_event()},
                                            {"recommended_accel", w.recommended_accel()},
                                            {"reason", w.reason()}};
          std::printf("%s\n", aras::runtime::dump_json(json).c_str());
          std::fflush(stdout);
        },
        aras::runtime::Node::InputRole::kOptional);

    aras::msg::VehicleState state;
    state.valid(true);
    state.speed(speed);
    node.every(0.01, [&] {
      state.x(position());
      state_writer.publish(state);
    });
    aras::msg::RoadAhead ahead;
    ahead.valid(true);
    ahead.road_id("straight");
    ahead.lane_id(-1);
    ahead.sample_spacing(kSpacing);
    ahead.kappa(std::vector<double>(kSamples, 0.0));
    ahead.b_left(std::vector<double>(kSamples, 1.75));
    ahead.b_right(std::vector<double>(kSamples, -1.75));
    ahead.distance_to_next_curve(-1.0);
    std::vector<double> limits(kSamples);
    node.every(0.1, [&] {
      const double s = position();
      for (int i = 0; i < kSamples; ++i)
        limits[i] = s + i * kSpacing < zone_start ? limit : lower_limit;
      ahead.s(s);
      ahead.speed_limit(limits);
      road_writer.publish(ahead);
    });
    return node.spin();
  });
}
