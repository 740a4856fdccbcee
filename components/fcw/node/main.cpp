// aras-fcw: the frontal collision warning node. Reads aras/sensor/radar, aras/state/vehicle and
// aras/road/ahead, judges the target ahead at the configured rate and publishes the
// FRONTAL_COLLISION_WARNING instance of aras/warning; UNAVAILABLE while the radar or the state is
// stale, invalid or faulty. Without a road ahead the lane is predicted from the yaw rate.
//   aras-fcw [--config FILE]   (default: config/fcw/fcw.yaml)
#include "aras/fcw/collision_warning.hpp"
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/sensorPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"
#include "aras/warning/warning_sample.hpp"

namespace {

using aras::runtime::Input;
namespace msg = aras::msg;
namespace fcw = aras::fcw;

double seconds(const msg::Header& header) { return static_cast<double>(header.stamp_ns()) * 1e-9; }

void to_core(const Input<msg::RadarPubSubType>& input, fcw::RadarInput& out) {
  out.status = input.status();
  if (const msg::Radar* radar = input.latest()) {
    out.sensor_ok = radar->valid();
    out.target = radar->target_valid();
    out.time = seconds(radar->header());
    out.range = radar->range();
    out.range_rate = radar->range_rate();
    out.azimuth = radar->azimuth();
  }
}

void to_core(const Input<msg::VehicleStatePubSubType>& input, fcw::StateInput& out) {
  out.status = input.status();
  if (const msg::VehicleState* state = input.latest()) {
    out.valid = state->valid();
    out.speed = state->speed();
    out.accel_x = state->accel_x();
    out.yaw_rate = state->yaw_rate();
  }
}

void to_core(const Input<msg::RoadAheadPubSubType>& input, fcw::RoadInput& out) {
  out.status = input.status();
  if (const msg::RoadAhead* road = input.latest()) {
    out.valid = road->valid();
    out.n = road->n();
    out.alpha = road->alpha();
    out.spacing = road->sample_spacing();
    out.kappa = road->kappa();
    out.b_left = road->b_left();
    out.b_right = road->b_right();
  }
}

int run(const aras::runtime::ConfigNode& config) {
  const fcw::FcwOptions options = fcw::load_fcw_options(config);
  const auto node_options = aras::runtime::load_node_options(config, "fcw");
  config.finish();
  fcw::CollisionWarning warning_function(options);

  aras::runtime::Node node(node_options);
  auto& writer =
      node.advertise(aras::bus::kWarning,
                     aras::warning::instance_key(msg::ARAS_FUNCTION_FRONTAL_COLLISION_WARNING));
  auto& radar = node.input(aras::bus::kRadar);
  auto& state = node.input(aras::bus::kVehicleState);
  // Optional: without it the lane is predicted from the yaw rate (health says so).
  auto& road = node.input(aras::bus::kRoadAhead, aras::runtime::Node::InputRole::kOptional);
  fcw::Inputs inputs;
  msg::Warning warning;
  node.every(
      1.0 / options.rate,
      [&] {
        to_core(radar, inputs.radar);
        to_core(state, inputs.state);
        to_core(road, inputs.road);
        const fcw::StepOutput out = warning_function.step(node.now(), inputs);
        aras::warning::to_idl(out.decision, msg::ARAS_FUNCTION_FRONTAL_COLLISION_WARNING, warning);
        writer.publish(warning);
        node.set_health(out.health.state, out.health.reason);
        node.set_metric("required deceleration [m/s^2]", out.assessment.required_decel);
        node.set_metric("target offset from the lane centre [m]", out.assessment.lateral_offset);
      },
      aras::runtime::Node::Tick::kAlsoWhenAnInputIsLost);
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(argc, argv, "aras-fcw", "fcw/fcw.yaml", run);
}
