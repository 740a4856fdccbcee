// aras-cw: the Curve Warning node. Subscribes aras/state/vehicle and aras/road/ahead, plans the
// preview manoeuvre at the configured rate and publishes aras/cw/preview and the CURVE_WARNING
// instance of aras/warning; UNAVAILABLE while an input is stale or invalid.
//   aras-cw [--config FILE]   (default: config/cw/cw.yaml of the installation or source tree)
// A bad configuration is a one-line error and exit code 2, before the node joins the bus.
#include <algorithm>
#include <cstdio>
#include <string>

#include "aras/cw/curve_warning.hpp"
#include "aras/cw/options.hpp"
#include "aras/cw/preview_planner.hpp"
#include "aras/msg/cwPubSubTypes.h"
#include "aras/msg/roadPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/msg/warningPubSubTypes.h"
#include "aras/runtime/node.hpp"
#include "aras/runtime/paths.hpp"

namespace {

using aras::runtime::ConfigError;
using aras::runtime::ConfigNode;
using aras::runtime::HealthState;

aras::msg::WarningLevel to_idl(aras::cw::WarningLevel level) {
  switch (level) {
    case aras::cw::WarningLevel::kNone:
      return aras::msg::WARNING_LEVEL_NONE;
    case aras::cw::WarningLevel::kCautionary:
      return aras::msg::WARNING_LEVEL_CAUTIONARY;
    case aras::cw::WarningLevel::kImminent:
      return aras::msg::WARNING_LEVEL_IMMINENT;
    case aras::cw::WarningLevel::kUnavailable:
      return aras::msg::WARNING_LEVEL_UNAVAILABLE;
  }
  return aras::msg::WARNING_LEVEL_UNAVAILABLE;
}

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
aras::cw::VehicleState to_core(const aras::msg::VehicleState& state,
                               const aras::msg::RoadAhead& road) {
  aras::cw::VehicleState out;
  out.speed = state.speed();
  out.accel_x = state.accel_x();
  out.yaw_rate = state.yaw_rate();
  out.yaw_accel = state.yaw_accel();
  out.roll = state.roll();
  out.roll_rate = state.roll_rate();
  out.offset = road.n();
  out.heading = road.alpha();
  return out;
}

// False (and `why` set) when the sample cannot be planned on.
bool to_core(const aras::msg::RoadAhead& road, aras::cw::RoadAhead& out, std::string& why) {
  const std::size_t samples = road.kappa().size();
  if (samples < 2 || road.b_left().size() != samples || road.b_right().size() != samples ||
      !(road.sample_spacing() > 0.0)) {
    why = "aras/road/ahead: inconsistent sample arrays or spacing";
    return false;
  }
  out.s = road.s();
  out.spacing = road.sample_spacing();
  out.kappa = road.kappa();
  out.b_left = road.b_left();
  out.b_right = road.b_right();
  out.distance_to_next_curve = road.distance_to_next_curve();
  out.offset = 0.0;
  return true;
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
  out.level(to_idl(decision.level));
  out.risk_index(decision.risk_index);
  out.distance_to_event(decision.distance_to_curve);
  out.time_to_event(decision.time_to_curve);
  out.recommended_accel(decision.recommended_accel);
  out.reason(decision.reason);
}

int run(int argc, char** argv) {
  const std::string config_file = aras::runtime::node_config_file(argc, argv, "cw/cw.yaml");
  const ConfigNode config = ConfigNode::load_file(config_file);
  const std::string dir = config_file.substr(0, config_file.find_last_of('/') + 1);
  const aras::cw::CwOptions options = aras::cw::load_cw_options(config, dir + "profiles");
  const aras::runtime::NodeOptions node_options = aras::runtime::load_node_options(config, "cw");
  config.finish();

  aras::cw::PreviewPlanner planner(options.planner, options.vehicle, options.rider,
                                   options.friction);
  const double period = 1.0 / options.plan_rate;
  // A solve may use most of a period, never more than configured.
  planner.set_max_solve_time(std::min(options.planner.max_solve_time, 0.8 * period));
  aras::cw::CurveWarning warning(options.warning);

  aras::runtime::Node node(node_options);
  auto& preview_writer = node.advertise(aras::bus::kPreview);
  auto& warning_writer = node.advertise(aras::bus::kWarning);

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

  aras::cw::RoadAhead road_ahead;
  // The plan's s axis: distance ridden since start (speed integrated over state stamps). The
  // road's own s restarts on every road and runs backwards on lanes driven against it, so it
  // cannot carry the warm start from one plan to the next.
  double ridden = 0.0;
  std::uint64_t ridden_stamp = 0;
  aras::msg::PreviewManoeuvre preview;
  aras::msg::Warning warning_sample;
  node.every(period, [&] {
    const double now =
        aras::runtime::ns_to_s(static_cast<std::int64_t>(aras::runtime::monotonic_ns()));
    std::string why;
    if (!have_state || !state_input.fresh()) {
      why = "aras/state/vehicle: " + state_input.status().reason;
    } else if (!have_road || !road_input.fresh()) {
      why = "aras/road/ahead: " + road_input.status().reason;
    } else if (!state.valid()) {
      why = "aras/state/vehicle: fusion reports an invalid state";
    } else if (!road.valid()) {
      why = "aras/road/ahead: off the map";
    } else if (!to_core(road, road_ahead, why)) {
      node.count_drop();
    }
    if (!why.empty()) {
      to_idl(warning.unavailable(now, why), warning_sample);
      warning_sample.header().stamp_ns(0);
      warning_writer.publish(warning_sample);
      node.set_health(HealthState::kDegraded, why);
      return;
    }

    const std::uint64_t stamp = state.header().stamp_ns();
    if (ridden_stamp != 0 && stamp > ridden_stamp) {
      ridden +=
          state.speed() * aras::runtime::ns_to_s(static_cast<std::int64_t>(stamp - ridden_stamp));
    }
    ridden_stamp = stamp;
    road_ahead.s = ridden;
    // The road ahead was matched from the state of its stamp; the vehicle has moved on since.
    const std::uint64_t road_stamp = road.header().stamp_ns();
    if (road_stamp != 0 && stamp > road_stamp) {
      road_ahead.offset = std::clamp(
          state.speed() * aras::runtime::ns_to_s(static_cast<std::int64_t>(stamp - road_stamp)),
          0.0, 0.5 * road_ahead.length());
      if (road_ahead.distance_to_next_curve > 0.0) {
        road_ahead.distance_to_next_curve =
            std::max(0.0, road_ahead.distance_to_next_curve - road_ahead.offset);
      }
    }
    const auto& plan = planner.plan(to_core(state, road), road_ahead);
    to_idl(plan, preview);
    preview.state_stamp_ns(state.header().stamp_ns());
    preview.header().stamp_ns(0);
    preview_writer.publish(preview);
    to_idl(warning.update(now, plan, state.speed(), road_ahead), warning_sample);
    warning_sample.header().stamp_ns(0);
    warning_writer.publish(warning_sample);
    if (plan.status == aras::cw::PlanStatus::kOk) {
      node.set_health(HealthState::kOk, "");
    } else {
      node.set_health(HealthState::kDegraded, plan.status == aras::cw::PlanStatus::kDegraded
                                                  ? "solver overran or failed: last plan shifted"
                                                  : "no valid preview manoeuvre");
    }
  });
  return node.spin();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "aras-cw: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aras-cw: %s\n", e.what());
    return 1;
  }
}
