// aras-cw: the Curve Warning node. Subscribes aras/state/vehicle and aras/road/ahead, plans the
// preview manoeuvre at the configured rate and publishes aras/cw/preview and the CURVE_WARNING
// instance of aras/warning; UNAVAILABLE while an input is stale or invalid.
//   aras-cw [--config FILE]   (default: config/cw/cw.yaml of the installation or source tree)
// A bad configuration is a one-line error and exit code 2, before the node joins the bus.
#include <string>
#include <utility>

#include "aras/cw/curve_warning_function.hpp"
#include "aras/cw/options.hpp"
#include "aras/msg/cwPubSubTypes.h"
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/files.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"
#include "aras/warning/warning_sample.hpp"

namespace {

using aras::runtime::ConfigNode;

aras::msg::PlanStatus to_idl(aras::cw::PlanStatus status) {
  switch (status) {
    case aras::cw::PlanStatus::kOk:
      return aras::msg::PLAN_STATUS_OK;
    case aras::cw::PlanStatus::kDegraded:
      return aras::msg::PLAN_STATUS_DEGRADED;
    case aras::cw::PlanStatus::kFailed:
      return aras::msg::PLAN_STATUS_FAILED;
  }
  return aras::msg::PLAN_STATUS_FAILED;
}

// The planner's initial state: dynamics from fusion, lane coordinates from the digital road.
void to_core(const aras::msg::VehicleState& state, const aras::msg::RoadAhead& road,
             aras::cw::StateInput& out) {
  out.valid = state.valid();
  out.stamp_ns = state.header().stamp_ns();
  out.state.speed = state.speed();
  out.state.accel_x = state.accel_x();
  out.state.yaw_rate = state.yaw_rate();
  out.state.yaw_accel = state.yaw_accel();
  out.state.roll = state.roll();
  out.state.roll_rate = state.roll_rate();
  out.state.roll_std = state.roll_std();
  out.state.offset = road.n();
  out.state.heading = road.alpha();
}

void to_core(const aras::msg::RoadAhead& road, aras::cw::RoadInput& out) {
  out.valid = road.valid();
  out.stamp_ns = road.header().stamp_ns();
  out.ahead.spacing = road.sample_spacing();
  out.ahead.kappa = road.kappa();
  out.ahead.b_left = road.b_left();
  out.ahead.b_right = road.b_right();
  out.ahead.distance_to_next_curve = road.distance_to_next_curve();
}

// A topic with no sample yet counts as stale whatever its reader says.
template <class Input>
aras::cw::InputFreshness freshness(bool received, const Input& input) {
  const aras::runtime::InputStatus status = input.status();
  return {received && !status.stale, status.reason};
}

void to_idl(const aras::cw::PreviewManoeuvre& plan, aras::msg::PreviewManoeuvre& out) {
  out.status(to_idl(plan.status));
  out.solve_time(plan.solve_time);
  out.iterations(static_cast<std::uint32_t>(plan.iterations));
  out.cost(plan.cost);
  out.s(plan.s);
  out.t(plan.t);
  out.u(plan.u);
  out.a_x(plan.a_x);
  out.j_x(plan.j_x);
  out.omega_psi(plan.omega_psi);
  out.a_psi(plan.a_psi);
  out.j_psi(plan.j_psi);
  out.phi(plan.phi);
  out.omega_phi(plan.omega_phi);
  out.n(plan.n);
  out.alpha(plan.alpha);
  out.kappa(plan.kappa);
}

void to_idl(const aras::cw::WarningDecision& decision, aras::msg::Warning& out) {
  out.function(aras::msg::ARAS_FUNCTION_CURVE_WARNING);
  out.level(aras::warning::to_idl(decision.level));
  out.risk_index(decision.risk_index);
  out.distance_to_event(decision.distance_to_curve);
  out.time_to_event(decision.time_to_curve);
  out.recommended_accel(decision.recommended_accel);
  out.reason(decision.reason);
}

int run(const ConfigNode& config) {
  // The rider profiles are files beside cw.yaml.
  const aras::cw::CwOptions options =
      aras::cw::load_cw_options(config, aras::runtime::beside(config.file(), "profiles"));
  const aras::runtime::NodeOptions node_options = aras::runtime::load_node_options(config, "cw");
  config.finish();

  aras::cw::CurveWarningFunction function(options,
                                          node_options.clock == aras::runtime::ClockMode::kWall
                                              ? aras::cw::SolveBudget::kWallClock
                                              : aras::cw::SolveBudget::kUntimed);
  const double period = 1.0 / options.plan_rate;

  aras::runtime::Node node(node_options);
  auto& preview_writer = node.advertise(aras::bus::kPreview);
  auto& warning_writer = node.advertise(
      aras::bus::kWarning, aras::warning::instance_key(aras::msg::ARAS_FUNCTION_CURVE_WARNING));

  aras::msg::VehicleState state;
  aras::msg::RoadAhead road;
  bool have_state = false;
  bool have_road = false;
  auto& state_input =
      node.subscribe(aras::bus::kVehicleState, [&](const aras::msg::VehicleState& sample) {
        state = sample;
        have_state = true;
      });
  auto& road_input = node.subscribe(aras::bus::kRoadAhead, [&](const aras::msg::RoadAhead& sample) {
    road = sample;
    have_road = true;
  });

  aras::cw::StateInput state_in;
  aras::cw::RoadInput road_in;
  aras::msg::PreviewManoeuvre preview;
  aras::msg::Warning warning_sample;
  auto publish = [&](const aras::cw::StepOutput& out) {
    if (out.dropped) node.count_drop();
    if (out.plan != nullptr) {
      to_idl(*out.plan, preview);
      preview.state_stamp_ns(state_in.stamp_ns);
      preview_writer.publish(preview);
    }
    to_idl(out.warning, warning_sample);
    warning_writer.publish(warning_sample);
    node.set_health(out.health.state, out.health.reason);
  };
  // On the wall clock the solve runs on the node's worker, so that inputs, health and the watchdog
  // go on during a long one; a period that finds it still running is judged on the last plan
  // (skip, never queue). In lockstep a step waits for its solve; in free-running simulated time
  // the step solves on the loop: either way the decisions do not depend on the machine's load.
  const bool off_the_loop = node_options.clock != aras::runtime::ClockMode::kSim;
  aras::cw::StateInput state_now;  // this period's inputs, swapped in: their buffers are reused
  aras::cw::RoadInput road_now;
  // The inputs as they are now, into the buffers no solve is using.
  auto take_latest = [&] {
    state_now.freshness = freshness(have_state, state_input);
    road_now.freshness = freshness(have_road, road_input);
    to_core(state, road, state_now);
    to_core(road, road_now);
  };
  node.every(
      period,
      [&] {
        take_latest();
        if (node.job_running()) {
          publish(function.overrun(node.now(), state_now, road_now));
          return;
        }
        std::swap(state_in, state_now);
        std::swap(road_in, road_now);
        if (!off_the_loop) {
          publish(function.step(node.now(), state_in, road_in));
          return;
        }
        aras::cw::StepOutput out;
        if (!function.prepare(state_in, road_in, out)) {
          publish(out);
          return;
        }
        node.start_job([&] { function.plan(); },
                       [&] {
                         take_latest();
                         publish(function.finish(node.now(), state_now, road_now));
                       });
      },
      aras::runtime::Node::Tick::kAlsoWhenAnInputIsLost);
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(argc, argv, "aras-cw", "cw/cw.yaml", run);
}
