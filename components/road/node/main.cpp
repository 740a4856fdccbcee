// aras-road-node: the digital road on the bus. Subscribes aras/state/vehicle (map-frame pose),
// matches it to the configured OpenDRIVE map and publishes aras/road/ahead at the configured
// rate; valid = false (and health DEGRADED) while the state is stale or the vehicle is off the map.
//   aras-road-node [--config FILE]   (default: config/road/road.yaml)
#include <cmath>
#include <string>

#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/road/map.hpp"
#include "aras/road/map_matcher.hpp"
#include "aras/road/options.hpp"
#include "aras/road/road_ahead.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"

namespace {

using aras::runtime::ConfigNode;
using aras::runtime::HealthState;

struct RoadNodeOptions {
  std::string map_file;
  double rate = 10.0;  // [Hz]
  aras::road::RoadAheadOptions ahead;
  aras::road::MatchOptions matching;
};

RoadNodeOptions load_options(const ConfigNode& config) {
  RoadNodeOptions o;
  o.map_file = aras::runtime::beside(config.file(), config.text("map"));
  o.rate = config.number("rate", 1.0, 100.0);
  o.ahead = aras::road::load_road_ahead_options(config.child("ahead"));
  const ConfigNode m = config.child("matching");
  o.matching.max_off_lane = m.number("max_off_lane", 0.0, 20.0);
  o.matching.max_heading_error = m.number("max_heading_error", 0.05, 3.2);
  o.matching.search_radius = m.number("search_radius", 1.0, 500.0);
  o.matching.switch_margin = m.number("switch_margin", 0.0, 100.0);
  o.matching.switch_after = static_cast<int>(m.integer("switch_after", 1, 100));
  o.matching.retain_distance = m.number("retain_distance", 0.0, 100.0);
  o.matching.lane_hysteresis = m.number("lane_hysteresis", 0.0, 10.0);
  return o;
}

// On the bus +infinity is "no limit", as in the map, and 0 "not known" (idl/road.idl): no real
// limit is 0, whereas a NaN would slip through a careless reader's comparisons unnoticed.
double bus_speed_limit(double limit) { return std::isnan(limit) ? 0.0 : limit; }

int run(const ConfigNode& config) {
  const RoadNodeOptions options = load_options(config);
  const aras::runtime::NodeOptions node_options = aras::runtime::load_node_options(config, "road");
  config.finish();
  const aras::road::Map map = aras::road::load_opendrive(options.map_file);
  aras::road::MapMatcher matcher(map, options.matching);

  aras::runtime::Node node(node_options);
  auto& writer = node.advertise(aras::bus::kRoadAhead);
  aras::msg::VehicleState state;
  bool have_state = false;
  auto& state_input =
      node.subscribe(aras::bus::kVehicleState, [&](const aras::msg::VehicleState& sample) {
        state = sample;
        have_state = true;
      });

  aras::msg::RoadAhead out;
  std::vector<double> kappa, b_left, b_right, limits;
  node.every(1.0 / options.rate, [&] {
    // The road ahead is valid for the position it was matched from: the state's stamp.
    const std::uint64_t stamp = have_state ? state.header().stamp_ns() : node.now_ns();
    out.sample_spacing(options.ahead.step);
    std::string why;
    aras::road::MapMatch match;
    if (!have_state || !state_input.fresh()) {
      why = "aras/state/vehicle: " + state_input.status().reason;
    } else if (!state.valid()) {
      why = "aras/state/vehicle: fusion reports an invalid state";
    } else {
      match = matcher.match(state.x(), state.y(), state.yaw());
      if (!match.valid) why = "off the map";
    }
    if (!why.empty()) {
      out.valid(false);
      out.road_id(match.road ? match.road->id : "");
      out.kappa().clear();
      out.b_left().clear();
      out.b_right().clear();
      out.speed_limit().clear();
      out.distance_to_next_curve(-1.0);
      writer.publish(out, stamp);
      node.set_health(HealthState::kDegraded, why);
      return;
    }
    const aras::road::RoadAhead ahead =
        aras::road::road_ahead(map, {match.road, match.lane, match.s}, options.ahead);
    kappa.clear(), b_left.clear(), b_right.clear(), limits.clear();
    for (const auto& sample : ahead.samples) {
      kappa.push_back(sample.kappa);
      b_left.push_back(sample.b_left);
      b_right.push_back(sample.b_right);
      limits.push_back(bus_speed_limit(sample.speed_limit));
    }
    out.valid(true);
    out.road_id(match.road->id);
    out.lane_id(match.lane);
    out.s(match.s);
    out.n(match.n);
    out.alpha(match.alpha);
    out.kappa(kappa);
    out.b_left(b_left);
    out.b_right(b_right);
    out.speed_limit(limits);
    out.distance_to_next_curve(ahead.next_curve_start);
    writer.publish(out, stamp);
    node.set_health(HealthState::kOk, ahead.dead_end ? "road ahead ends within the horizon" : "");
  });
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(argc, argv, "aras-road-node", "road/road.yaml", run);
}
