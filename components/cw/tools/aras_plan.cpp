// aras-plan: the offline preview-manoeuvre planner on an OpenDRIVE road.
//   aras-plan --road FILE.xodr [--road-id ID] [--lane ID] --s0 M --speed MPS [--ax MPS2] [--n M]
//             [--alpha RAD] [--roll RAD] [--yaw-rate RADPS] [--profile NAME|FILE] [--json]
//             [--untimed] [--solver ipopt|fast|rti] [--approach D --step M] [--config FILE]
// Plans once (or every M metres over D metres, warm-started as the node does) in a driving lane:
// by default the road's right-hand driving lane that is wide enough at s0. Bad input, an
// impossible initial state included: one line on stderr, exit 2 (runtime/cli.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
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
#include "aras/runtime/cli.hpp"
#include "aras/runtime/paths.hpp"
#include "aras/runtime/statistics.hpp"
#include "planner_road.hpp"

namespace {

// Members in the order written, as the README documents them.
using Json = nlohmann::ordered_json;
using aras::runtime::percentile;

constexpr const char* kUsage =
    "usage: aras-plan --road FILE.xodr [--road-id ID] [--lane ID] --s0 M --speed MPS [--ax MPS2]\n"
    "                 [--n M] [--alpha RAD] [--roll RAD] [--yaw-rate RADPS]\n"
    "                 [--profile NAME|FILE] [--json] [--untimed] [--solver ipopt|fast|rti]\n"
    "                 [--approach D --step M] [--config FILE]";

struct Arguments {
  std::string road_file;
  std::optional<std::string> road_id;
  std::optional<int> lane;
  double s0 = 0.0;                       // [m]
  double speed = 0.0;                    // [m/s]
  double ax = 0.0;                       // [m/s^2]
  double n = 0.0;                        // [m]
  double alpha = 0.0;                    // [rad]
  std::optional<double> roll, yaw_rate;  // [rad], [rad/s]
  std::optional<double> approach, step;  // [m]
  std::optional<std::string> profile;
  std::string config;
  bool json = false;
  bool untimed = false;
  std::optional<std::string> solver;  // the config's planner.solver when absent
};

// Bounds, so that one argument cannot ask for unbounded work.
constexpr double kMaxApproach = 100'000.0;  // [m]
constexpr double kMinStep = 0.1;            // [m]
constexpr double kMaxPlans = 100'000;       // --approach / --step [-]

std::unique_ptr<CLI::App> command_line(Arguments& a) {
  using aras::runtime::any_number;
  using aras::runtime::positive;
  auto app = aras::runtime::make_cli("aras-plan", kUsage);
  app->add_option("--road", a.road_file, "OpenDRIVE file")->type_name("FILE.xodr")->required();
  app->add_option("--road-id", a.road_id, "road of the file (default: its first)")->type_name("ID");
  app->add_option("--lane", a.lane,
                  "OpenDRIVE id of the driven lane (default: the right-hand "
                  "driving lane at least 2 m wide at s0)")
      ->type_name("ID");
  app->add_option("--s0", a.s0, "start along the road [m]")
      ->type_name("M")
      ->check(any_number())
      ->required();
  app->add_option("--speed", a.speed, "initial speed [m/s]")
      ->type_name("MPS")
      ->check(positive())
      ->required();
  app->add_option("--ax", a.ax, "initial longitudinal acceleration [m/s^2]")
      ->type_name("MPS2")
      ->check(any_number());
  app->add_option("--n", a.n, "initial lateral offset from the lane centre [m]")
      ->type_name("M")
      ->check(any_number());
  app->add_option("--alpha", a.alpha, "initial heading relative to the road [rad]")
      ->type_name("RAD")
      ->check(any_number());
  app->add_option("--roll", a.roll, "initial roll angle (default: steady state) [rad]")
      ->type_name("RAD")
      ->check(any_number());
  app->add_option("--yaw-rate", a.yaw_rate, "initial yaw rate (default: steady state) [rad/s]")
      ->type_name("RADPS")
      ->check(any_number());
  app->add_option("--profile", a.profile, "rider profile, by name or file")->type_name("NAME|FILE");
  app->add_flag("--json", a.json, "the plan as one JSON object");
  app->add_flag("--untimed", a.untimed,
                "solve to convergence within the iteration cap, without the wall-time caps (the "
                "results then do not depend on the machine's load)");
  app->add_option("--solver", a.solver,
                  "ipopt (the reference), fast (the structured interior point, converged) or rti "
                  "(its real-time iterations along --approach); default: the config's")
      ->check(CLI::IsMember({"ipopt", "fast", "rti"}));
  CLI::Option* approach =
      app->add_option("--approach", a.approach, "plan every --step metres over D metres [m]")
          ->type_name("D")
          ->check(aras::runtime::number_in(0.1, kMaxApproach));
  CLI::Option* step = app->add_option("--step", a.step, "distance between plans [m]")
                          ->type_name("M")
                          ->check(aras::runtime::number_in(kMinStep, 1000.0));
  approach->needs(step);
  step->needs(approach);
  aras::runtime::add_config_option(*app, a.config, "cw/cw.yaml");
  return app;
}

Json write_plan(const aras::cw::CwOptions& o, const aras::cw::PreviewManoeuvre& p,
                const aras::cw::WarningDecision& w) {
  const char* status = p.status == aras::cw::PlanStatus::kOk         ? "ok"
                       : p.status == aras::cw::PlanStatus::kDegraded ? "degraded"
                                                                     : "failed";
  Json out;
  out["status"] = status;
  out["solve_ms"] = p.solve_time * 1e3;
  out["iterations"] = p.iterations;
  out["solved_by"] = p.solved_by;
  out["response_time"] = p.response_time;
  out["profile"] = {{"name", o.rider.name},
                    {"ax_brake_max", o.rider.ax_brake_max},
                    {"ax_accel_max", o.rider.ax_accel_max},
                    {"ay_max", o.rider.ay_max},
                    {"ax_friction_max", o.friction.ax_max},
                    {"ay_friction_max", o.friction.ay_max}};
  out["vehicle"] = {{"m", o.vehicle.m}, {"h", o.vehicle.h}, {"rho_x", o.vehicle.rho_x},
                    {"R", o.vehicle.R}, {"r", o.vehicle.r}, {"I_W", o.vehicle.I_W},
                    {"g", o.vehicle.g}};
  // A failed plan cannot judge: "unavailable", never "none", and it has no preview to print.
  out["warning"] = {{"level", to_string(w.level)},
                    {"initial_jerk", w.initial_jerk},
                    {"distance_to_curve", w.distance_to_curve},
                    {"time_to_curve", w.time_to_curve},
                    {"recommended_accel", w.recommended_accel},
                    {"risk_index", w.risk_index},
                    {"reason", w.reason}};
  if (p.status == aras::cw::PlanStatus::kFailed) {
    const std::vector<double> none;
    out["preview"] = Json::object();
    for (const char* name : {"s", "t", "u", "ax", "jx", "omega_psi", "a_psi", "j_psi", "phi",
                             "omega_phi", "n", "alpha", "kappa", "b_left", "b_right"}) {
      out["preview"][name] = none;
    }
    return out;
  }
  out["preview"] = {{"s", p.s},
                    {"t", p.t},
                    {"u", p.u},
                    {"ax", p.a_x},
                    {"jx", p.j_x},
                    {"omega_psi", p.omega_psi},
                    {"a_psi", p.a_psi},
                    {"j_psi", p.j_psi},
                    {"phi", p.phi},
                    {"omega_phi", p.omega_phi},
                    {"n", p.n},
                    {"alpha", p.alpha},
                    {"kappa", p.kappa},
                    {"b_left", p.b_left},
                    {"b_right", p.b_right}};
  return out;
}

std::string text(double value) {
  char out[32];
  std::snprintf(out, sizeof out, "%g", value);
  return out;
}

// An initial state the planner's bounds exclude would only run a failing solve: refused.
void check_initial_state(const Arguments& a, const aras::cw::CwOptions& o, double lane_width) {
  auto refuse = [](const std::string& option, double value, const std::string& range) {
    throw aras::runtime::UserError(option + ": " + text(value) + " is outside " + range);
  };
  const aras::cw::PlannerOptions& p = o.planner;
  if (std::abs(a.ax) > o.friction.ax_max) {
    refuse("--ax", a.ax, "the friction limit +-" + text(o.friction.ax_max) + " m/s^2");
  }
  // From the lane's centre, up to one lane width past either of its borders.
  if (std::abs(a.n) > 1.5 * lane_width) {
    refuse("--n", a.n,
           "+-" + text(1.5 * lane_width) +
               " m (the lane and one lane "
               "width beside it)");
  }
  if (std::abs(a.alpha) > p.max_heading) {
    refuse("--alpha", a.alpha, "the planner's max_heading +-" + text(p.max_heading) + " rad");
  }
  if (a.roll && std::abs(*a.roll) > p.max_roll) {
    refuse("--roll", *a.roll, "the planner's max_roll +-" + text(p.max_roll) + " rad");
  }
  if (a.yaw_rate && std::abs(*a.yaw_rate) > aras::cw::kMaxYawRate) {
    refuse("--yaw-rate", *a.yaw_rate, "+-" + text(aras::cw::kMaxYawRate) + " rad/s");
  }
}

Json stats(const std::vector<double>& values) {
  return {{"median", percentile(values, 0.5)},
          {"p99", percentile(values, 0.99)},
          {"max", percentile(values, 1.0)}};
}

int run(const Arguments& args) {
  if (args.approach && *args.approach / *args.step > kMaxPlans) {
    throw aras::runtime::UserError("--approach / --step: over " +
                                   std::to_string(static_cast<long long>(kMaxPlans)) + " plans");
  }
  const aras::road::Map map = aras::road::load_opendrive(args.road_file);
  const aras::road::Road& road =
      args.road_id ? *[&] {
        const auto* found = map.find_road(*args.road_id);
        if (found == nullptr) throw aras::runtime::UserError("--road-id: no road '" + *args.road_id + "' in " + args.road_file);
        return found;
      }()
                   : map.roads.front();
  if (args.s0 < 0.0 || args.s0 > road.length) {
    throw aras::runtime::UserError("--s0: " + std::to_string(args.s0) + " is off road " + road.id +
                                   " (0.." + std::to_string(road.length) + ")");
  }

  const auto config = aras::runtime::ConfigNode::load_file(args.config);
  const std::string dir = args.config.substr(0, args.config.find_last_of('/') + 1);
  aras::cw::CwOptions options = aras::cw::load_cw_options(config, dir + "profiles");
  config.skip("node");
  config.finish();
  const aras::cw::PlannerOptions& limits = options.planner;
  if (args.speed < limits.min_speed || args.speed > limits.max_speed) {
    throw aras::runtime::UserError(
        "--speed: " + std::to_string(args.speed) + " m/s is outside the planner's range [" +
        std::to_string(limits.min_speed) + ", " + std::to_string(limits.max_speed) + "] (" +
        args.config + ": planner.min_speed, max_speed)");
  }
  if (args.profile) options.rider = aras::cw::load_rider_profile(*args.profile, dir + "profiles");
  if (args.solver) {
    options.planner.solver = *args.solver == "fast"  ? aras::cw::OcpSolverKind::kFast
                             : *args.solver == "rti" ? aras::cw::OcpSolverKind::kRti
                                                     : aras::cw::OcpSolverKind::kIpopt;
  }
  if (options.rider.ax_brake_max > options.friction.ax_max ||
      options.rider.ay_max > options.friction.ay_max) {
    throw aras::runtime::UserError("--profile: the envelope of '" + options.rider.name +
                                   "' exceeds the friction limits");
  }

  // The road ahead as the road node samples it, curves included: its section of the road's file.
  const aras::road::RoadAheadOptions road_options = aras::road::load_road_ahead_options(
      aras::runtime::ConfigNode::load_file(aras::runtime::config_dir() + "/road/road.yaml")
          .child("ahead"));

  aras::cw::PreviewPlanner planner(options.planner, options.vehicle, options.rider,
                                   options.friction);
  if (args.untimed) planner.remove_time_caps();
  aras::cw::CurveWarning warning(options.warning, options.rider.ax_brake_max);

  const int lane = args.lane ? *args.lane : aras::road::default_lane(road, args.s0);
  const aras::road::Lane* driven = road.section_at(args.s0).find(lane);
  if (lane == 0 || driven == nullptr || driven->type != "driving") {
    throw aras::runtime::UserError("--lane: road " + road.id + " has no driving lane " +
                                   std::to_string(lane) + " at s = " + text(args.s0));
  }
  const double width = aras::road::lane_width(road, args.s0, lane);
  if (width < 1.0) {
    throw aras::runtime::UserError("--lane: lane " + std::to_string(lane) + " of road " + road.id +
                                   " is " + text(width) + " m wide at s = " + text(args.s0) +
                                   ": choose another with --lane");
  }
  check_initial_state(args, options, width);
  const aras::road::LanePosition start{&road, lane, args.s0};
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
  double previous_speed = args.speed;
  for (std::size_t k = 0; k < plans; ++k) {
    const aras::road::LanePosition here =
        args.approach ? aras::road::LanePosition{path[k].road, path[k].lane, path[k].s} : start;
    const double travelled = args.approach ? path[k].distance : 0.0;
    // As long as the road node publishes it (the planner's terminal speed looks beyond its
    // horizon), and longer at speeds whose horizon needs more.
    const double horizon =
        std::max(options.planner.min_horizon, options.planner.horizon_time * args.speed) + 50.0;
    aras::road::RoadAheadOptions ahead_options = road_options;
    ahead_options.length = std::max(road_options.length, horizon);
    const aras::road::RoadAhead ahead = aras::road::road_ahead(map, here, ahead_options);
    const aras::cw::RoadAhead planned_road =
        aras::cw::planner_road(ahead, args.s0 + travelled, ahead_options.step);

    aras::cw::VehicleState state;
    state.speed = std::sqrt(std::max(args.speed * args.speed + 2.0 * args.ax * travelled, 0.25));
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

    const aras::cw::PreviewManoeuvre& plan = planner.plan(state, planned_road);
    const aras::cw::WarningDecision decision =
        args.approach ? warning.update(time, plan, state.speed, planned_road)
                      : warning.assess(plan, state.speed, planned_road);
    solve_ms.push_back(plan.solve_time * 1e3);
    iterations.push_back(plan.iterations);
    if (args.json) {
      std::printf("%s\n", write_plan(options, plan, decision).dump().c_str());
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
      std::printf("%8.1f %8.2f %s %10.2f %10.1f %12.2f  %s (%s, %d it, %.0f ms)%s%s\n",
                  args.s0 + travelled, state.speed, to_curve,
                  plan.size() ? plan.u[static_cast<std::size_t>(lowest)] : 0.0,
                  plan.size() ? plan.s[static_cast<std::size_t>(lowest)] : 0.0,
                  decision.initial_jerk, to_string(decision.level),
                  plan.status == aras::cw::PlanStatus::kOk         ? "ok"
                  : plan.status == aras::cw::PlanStatus::kDegraded ? "degraded"
                                                                   : "failed",
                  plan.iterations, plan.solve_time * 1e3, decision.reason.empty() ? "" : ": ",
                  decision.reason.c_str());
    }
  }
  if (args.approach) {
    if (args.json) {
      const Json summary = {
          {"summary",
           {{"count", plans}, {"solve_ms", stats(solve_ms)}, {"iterations", stats(iterations)}}}};
      std::printf("%s\n", summary.dump().c_str());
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
  Arguments args;
  const auto app = command_line(args);
  return aras::runtime::run_cli(*app, argc, argv, [&] { return run(args); });
}
