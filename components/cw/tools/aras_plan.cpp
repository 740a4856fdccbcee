// aras-plan: the offline preview-manoeuvre planner on an OpenDRIVE road.
//   aras-plan --road FILE.xodr [--road-id ID] --s0 M --speed MPS [--ax MPS2] [--n M]
//             [--alpha RAD] [--roll RAD] [--yaw-rate RADPS] [--profile NAME|FILE] [--json]
//             [--approach D --step M] [--config FILE]
// Plans once (or every M metres over D metres, warm-started as the node does) driving in the
// road's +s direction in its right-hand driving lane. Bad input: one line on stderr, exit 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "aras/cw/curve_warning.hpp"
#include "aras/cw/options.hpp"
#include "aras/cw/preview_planner.hpp"
#include "aras/road/geometry.hpp"
#include "aras/road/map.hpp"
#include "aras/road/options.hpp"
#include "aras/road/road_ahead.hpp"
#include "aras/runtime/json_writer.hpp"
#include "aras/runtime/paths.hpp"
#include "aras/runtime/statistics.hpp"

namespace {

using aras::runtime::JsonWriter;
using aras::runtime::percentile;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr const char* kUsage =
    "usage: aras-plan --road FILE.xodr [--road-id ID] --s0 M --speed MPS [--ax MPS2] [--n M]\n"
    "                 [--alpha RAD] [--roll RAD] [--yaw-rate RADPS] [--profile NAME|FILE]\n"
    "                 [--json] [--approach D --step M] [--config FILE]\n";

struct Arguments {
  std::string road_file;
  std::optional<std::string> road_id;
  std::optional<double> s0, speed;
  double ax = 0.0, n = 0.0, alpha = 0.0;
  std::optional<double> roll, yaw_rate, approach, step;
  std::optional<std::string> profile;
  std::string config = aras::runtime::config_dir() + "/cw/cw.yaml";
  bool json = false;
};

double number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw UsageError(flag + ": '" + text + "' is not a number");
  }
  return value;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--json") {
      a.json = true;
      continue;
    }
    if (flag == "-h" || flag == "--help") {
      std::printf("%s", kUsage);
      std::exit(0);
    }
    if (i + 1 >= argc) throw UsageError(flag + ": missing value");
    const std::string value = argv[++i];
    if (flag == "--road")
      a.road_file = value;
    else if (flag == "--road-id")
      a.road_id = value;
    else if (flag == "--s0")
      a.s0 = number(flag, value);
    else if (flag == "--speed")
      a.speed = number(flag, value);
    else if (flag == "--ax")
      a.ax = number(flag, value);
    else if (flag == "--n")
      a.n = number(flag, value);
    else if (flag == "--alpha")
      a.alpha = number(flag, value);
    else if (flag == "--roll")
      a.roll = number(flag, value);
    else if (flag == "--yaw-rate")
      a.yaw_rate = number(flag, value);
    else if (flag == "--profile")
      a.profile = value;
    else if (flag == "--approach")
      a.approach = number(flag, value);
    else if (flag == "--step")
      a.step = number(flag, value);
    else if (flag == "--config")
      a.config = value;
    else
      throw UsageError("unknown option " + flag);
  }
  if (a.road_file.empty()) throw UsageError("--road FILE.xodr is required");
  if (!a.s0) throw UsageError("--s0 is required");
  if (!a.speed) throw UsageError("--speed is required");
  if (*a.speed <= 0.0)
    throw UsageError("--speed: must be positive, got " + std::to_string(*a.speed));
  if (a.approach.has_value() != a.step.has_value()) {
    throw UsageError("--approach and --step go together");
  }
  if (a.approach && *a.approach <= 0.0) throw UsageError("--approach: must be positive");
  if (a.step && *a.step <= 0.0) throw UsageError("--step: must be positive");
  return a;
}

aras::cw::RoadAhead to_planner(const aras::road::RoadAhead& ahead, double s, double step) {
  aras::cw::RoadAhead road;
  road.s = s;
  road.spacing = step;
  for (const auto& sample : ahead.samples) {
    road.kappa.push_back(sample.kappa);
    road.b_left.push_back(sample.b_left);
    road.b_right.push_back(sample.b_right);
  }
  road.distance_to_next_curve = ahead.next_curve_start;
  return road;
}

void write_array(JsonWriter& out, const char* name, const std::vector<double>& values) {
  out.key(name);
  out.begin_array();
  for (const double v : values) out.value(v);
  out.end_array();
}

void write_plan(JsonWriter& out, const aras::cw::CwOptions& o, const aras::cw::PreviewManoeuvre& p,
                const aras::cw::WarningDecision& w) {
  const char* status = p.status == aras::cw::PlanStatus::kOk         ? "ok"
                       : p.status == aras::cw::PlanStatus::kDegraded ? "degraded"
                                                                     : "failed";
  out.begin_object();
  out.field("status", status);
  out.field("solve_ms", p.solve_time * 1e3);
  out.field("iterations", static_cast<std::int64_t>(p.iterations));
  out.key("profile");
  out.begin_object();
  out.field("name", o.rider.name);
  out.field("ax_brake_max", o.rider.ax_brake_max);
  out.field("ax_accel_max", o.rider.ax_accel_max);
  out.field("ay_max", o.rider.ay_max);
  out.field("ax_friction_max", o.friction.ax_max);
  out.field("ay_friction_max", o.friction.ay_max);
  out.end_object();
  out.key("vehicle");
  out.begin_object();
  out.field("m", o.vehicle.m);
  out.field("h", o.vehicle.h);
  out.field("rho_x", o.vehicle.rho_x);
  out.field("R", o.vehicle.R);
  out.field("r", o.vehicle.r);
  out.field("I_W", o.vehicle.I_W);
  out.field("g", o.vehicle.g);
  out.end_object();
  out.key("warning");
  out.begin_object();
  const char* level = w.level == aras::cw::WarningLevel::kUnavailable ? "none" : to_string(w.level);
  out.field("level", level);
  out.field("initial_jerk", w.initial_jerk);
  out.field("distance_to_curve", w.distance_to_curve);
  out.field("time_to_curve", w.time_to_curve);
  out.field("recommended_accel", w.recommended_accel);
  out.field("risk_index", w.risk_index);
  out.end_object();
  out.key("preview");
  out.begin_object();
  write_array(out, "s", p.s);
  write_array(out, "t", p.t);
  write_array(out, "u", p.u);
  write_array(out, "ax", p.a_x);
  write_array(out, "jx", p.j_x);
  write_array(out, "omega_psi", p.omega_psi);
  write_array(out, "a_psi", p.a_psi);
  write_array(out, "j_psi", p.j_psi);
  write_array(out, "phi", p.phi);
  write_array(out, "omega_phi", p.omega_phi);
  write_array(out, "n", p.n);
  write_array(out, "alpha", p.alpha);
  write_array(out, "kappa", p.kappa);
  write_array(out, "b_left", p.b_left);
  write_array(out, "b_right", p.b_right);
  out.end_object();
  out.end_object();
}

void write_stats(JsonWriter& out, const char* name, const std::vector<double>& values) {
  out.key(name);
  out.begin_object();
  out.field("median", percentile(values, 0.5));
  out.field("p99", percentile(values, 0.99));
  out.field("max", percentile(values, 1.0));
  out.end_object();
}

int run(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  const aras::road::Map map = aras::road::load_opendrive(args.road_file);
  const aras::road::Road& road =
      args.road_id ? *[&] {
        const auto* found = map.find_road(*args.road_id);
        if (found == nullptr) throw UsageError("--road-id: no road '" + *args.road_id + "' in " + args.road_file);
        return found;
      }()
                   : map.roads.front();
  if (*args.s0 < 0.0 || *args.s0 > road.length) {
    throw UsageError("--s0: " + std::to_string(*args.s0) + " is off road " + road.id + " (0.." +
                     std::to_string(road.length) + ")");
  }

  const auto config = aras::runtime::ConfigNode::load_file(args.config);
  const std::string dir = args.config.substr(0, args.config.find_last_of('/') + 1);
  aras::cw::CwOptions options = aras::cw::load_cw_options(config, dir + "profiles");
  config.skip("node");
  config.finish();
  if (args.profile) options.rider = aras::cw::load_rider_profile(*args.profile, dir + "profiles");
  if (options.rider.ax_brake_max > options.friction.ax_max ||
      options.rider.ay_max > options.friction.ay_max) {
    throw UsageError("--profile: the envelope of '" + options.rider.name +
                     "' exceeds the friction limits");
  }

  // The road ahead as the road node samples it, curves included: its section of the road's file.
  const aras::road::RoadAheadOptions road_options = aras::road::load_road_ahead_options(
      aras::runtime::ConfigNode::load_file(aras::runtime::config_dir() + "/road/road.yaml")
          .child("ahead"));

  aras::cw::PreviewPlanner planner(options.planner, options.vehicle, options.rider,
                                   options.friction);
  aras::cw::CurveWarning warning(options.warning);

  const aras::road::LanePosition start{&road, aras::road::default_lane(road, *args.s0), *args.s0};
  const double approach = args.approach.value_or(0.0);
  const double step = args.step.value_or(1.0);
  // Plan starts along the driven lane, every `step` metres of its centre line.
  aras::road::RoadAheadOptions path_options;
  path_options.length = approach;
  path_options.step = step;
  const std::vector<aras::road::AheadSample> path =
      args.approach ? aras::road::road_ahead(map, start, path_options).samples
                    : std::vector<aras::road::AheadSample>{};
  const std::size_t plans = args.approach ? path.size() : 1;

  std::vector<double> solve_ms, iterations;
  double time = 0.0;
  double previous_speed = *args.speed;
  for (std::size_t k = 0; k < plans; ++k) {
    const aras::road::LanePosition here =
        args.approach ? aras::road::LanePosition{path[k].road, path[k].lane, path[k].s} : start;
    const double travelled = args.approach ? path[k].distance : 0.0;
    const double horizon =
        std::max(options.planner.min_horizon, options.planner.horizon_time * *args.speed) + 50.0;
    aras::road::RoadAheadOptions ahead_options = road_options;
    ahead_options.length = horizon;
    const aras::road::RoadAhead ahead = aras::road::road_ahead(map, here, ahead_options);
    const aras::cw::RoadAhead planner_road =
        to_planner(ahead, *args.s0 + travelled, ahead_options.step);

    aras::cw::VehicleState state;
    state.speed = std::sqrt(std::max(*args.speed * *args.speed + 2.0 * args.ax * travelled, 0.25));
    state.accel_x = args.ax;
    state.offset = args.n;
    state.heading = args.alpha;
    const double kappa = ahead.samples.empty() ? 0.0 : ahead.samples.front().kappa;
    state.yaw_rate = (k == 0 && args.yaw_rate) ? *args.yaw_rate : state.speed * kappa;
    state.roll = (k == 0 && args.roll) ? *args.roll
                                       : aras::vehicle::steady_turn_roll(
                                             options.vehicle, state.speed, state.yaw_rate);
    if (k > 0) time += 2.0 * step / (previous_speed + state.speed);
    previous_speed = state.speed;

    const aras::cw::PreviewManoeuvre& plan = planner.plan(state, planner_road);
    const aras::cw::WarningDecision decision =
        args.approach ? warning.update(time, plan, state.speed, planner_road)
                      : warning.assess(plan, state.speed, planner_road);
    solve_ms.push_back(plan.solve_time * 1e3);
    iterations.push_back(plan.iterations);
    if (args.json) {
      JsonWriter out;
      write_plan(out, options, plan, decision);
      std::printf("%s\n", out.str().c_str());
    } else {
      const auto lowest =
          plan.size() ? std::min_element(plan.u.begin(), plan.u.end()) - plan.u.begin() : 0;
      if (k == 0) {
        std::printf("%8s %8s %8s %10s %10s %12s  %s\n", "s [m]", "u [m/s]", "to curve",
                    "min u plan", "at s [m]", "j0 [m/s^3]", "warning");
      }
      char to_curve[16] = "       -";
      if (decision.distance_to_curve >= 0.0) {
        std::snprintf(to_curve, sizeof to_curve, "%7.1fm", decision.distance_to_curve);
      }
      std::printf("%8.1f %8.2f %s %10.2f %10.1f %12.2f  %s (%s, %d it, %.0f ms)\n",
                  *args.s0 + travelled, state.speed, to_curve,
                  plan.size() ? plan.u[static_cast<std::size_t>(lowest)] : 0.0,
                  plan.size() ? plan.s[static_cast<std::size_t>(lowest)] : 0.0,
                  decision.initial_jerk, to_string(decision.level),
                  plan.status == aras::cw::PlanStatus::kOk ? "ok" : "degraded/failed",
                  plan.iterations, plan.solve_time * 1e3);
    }
  }
  if (args.approach) {
    if (args.json) {
      JsonWriter out;
      out.begin_object();
      out.key("summary");
      out.begin_object();
      out.field("count", static_cast<std::uint64_t>(plans));
      write_stats(out, "solve_ms", solve_ms);
      write_stats(out, "iterations", iterations);
      out.end_object();
      out.end_object();
      std::printf("%s\n", out.str().c_str());
    } else {
      std::printf(
          "%zu plans: solve median %.1f ms, p99 %.1f ms, max %.1f ms; iterations median %.0f, max "
          "%.0f\n",
          plans, percentile(solve_ms, 0.5), percentile(solve_ms, 0.99), percentile(solve_ms, 1.0),
          percentile(iterations, 0.5), percentile(iterations, 1.0));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "aras-plan: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const aras::road::MapError& e) {
    std::fprintf(stderr, "aras-plan: %s\n", e.what());
    return 2;
  } catch (const aras::runtime::ConfigError& e) {
    std::fprintf(stderr, "aras-plan: %s\n", e.what());
    return 2;
  }
}
