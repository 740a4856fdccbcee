// aras-speed-alert: the speed alert node. Reads aras/state/vehicle and aras/road/ahead, judges the
// fused speed against the legal limits at the configured rate and publishes the SPEED_ALERT
// instance of aras/warning; UNAVAILABLE while an input is stale or invalid or no limit is known.
//   aras-speed-alert [--config FILE]   (default: config/speed_alert/speed_alert.yaml)
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"
#include "aras/speed_alert/speed_alert.hpp"
#include "aras/warning/warning_sample.hpp"

namespace {

using aras::runtime::Input;
namespace msg = aras::msg;
namespace sa = aras::speed_alert;

void to_core(const Input<msg::VehicleStatePubSubType>& input, sa::StateInput& out) {
  out.status = input.status();
  if (const msg::VehicleState* state = input.latest()) {
    out.valid = state->valid();
    out.stamp_ns = state->header().stamp_ns();
    out.speed = state->speed();
  }
}

void to_core(const Input<msg::RoadAheadPubSubType>& input, sa::RoadInput& out) {
  out.status = input.status();
  if (const msg::RoadAhead* road = input.latest()) {
    out.valid = road->valid();
    out.stamp_ns = road->header().stamp_ns();
    out.spacing = road->sample_spacing();
    out.speed_limit = road->speed_limit();
  }
}

int run(const aras::runtime::ConfigNode& config) {
  const sa::SpeedAlertOptions options = sa::load_speed_alert_options(config);
  const auto node_options = aras::runtime::load_node_options(config, "speed_alert");
  config.finish();
  sa::SpeedAlert alert(options);

  aras::runtime::Node node(node_options);
  auto& writer = node.advertise(aras::bus::kWarning,
                                aras::warning::instance_key(msg::ARAS_FUNCTION_SPEED_ALERT));
  auto& state = node.input(aras::bus::kVehicleState);
  auto& road = node.input(aras::bus::kRoadAhead);
  sa::Inputs inputs;
  msg::Warning warning;
  node.every(
      1.0 / options.rate,
      [&] {
        to_core(state, inputs.state);
        to_core(road, inputs.road);
        const sa::StepOutput out = alert.step(node.now(), inputs);
        if (out.dropped) node.count_drop();
        aras::warning::to_idl(out.decision, msg::ARAS_FUNCTION_SPEED_ALERT, warning);
        writer.publish(warning);
        node.set_health(out.health.state, out.health.reason);
      },
      aras::runtime::Node::Tick::kAlsoWhenAnInputIsLost);
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(argc, argv, "aras-speed-alert", "speed_alert/speed_alert.yaml",
                                 run);
}
