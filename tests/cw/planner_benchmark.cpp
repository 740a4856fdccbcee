// The solvers side by side on the same recorded approaches: Ipopt warm-started (the reference),
// the structured interior point converged (`fast`) and its real-time iterations (`rti`), each on
// its own (no Ipopt fallback) and without time caps, so that a slow solve is measured, not cut.
// Each benchmark replays one approach with one solver and reports median, p99 and max of the
// solve time and iterations of the warm-started plans (every plan but the first), the first
// plan's, a cold solve from a guess as after start-up or a reset (cold_ms, cold_it), the plans
// not OK, and how far its plans are from Ipopt's converged optimum at the same step: the
// relative cost difference (median and max over the plans) and the largest speed and roll
// difference over every node of every plan.
//   build/tests/cw/cw_planner_benchmark [--benchmark_filter=Rti]
// Approaches (25 m/s towards a 50 m radius curve at s = 300 m unless said):
//   Approach10Hz   plans every 2.5 m (10 Hz) from 300 m to 30 m before the curve
//   Last50m100Hz   every 0.25 m (100 Hz) over the last 50 m before it
//   Fast36mps      36 m/s towards a 200 m radius curve at 300 m, 10 Hz
//   PastEnvelope   20 m/s in the steady part of a 60 m radius curve (6.7 m/s^2 against the
//                  rider's 4), 10 Hz
//   Adherence      32 m/s from 40 m to 10 m before a 60 m radius curve: no plan stays inside
//                  the friction ellipse, 10 Hz
//   PastEnvelope100Hz, Adherence100Hz   the same at 100 Hz, as the node replans with `fast`
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "aras/cw/preview_planner.hpp"
#include "aras/runtime/statistics.hpp"
#include "shipped_options.hpp"
#include "synthetic_road.hpp"

namespace aras::cw {
namespace {

using runtime::percentile;

struct RecordedStep {
  VehicleState state;
  RoadAhead road;
};

std::vector<RecordedStep> approach(double speed, const testing::Curve& curve, double from,
                                   double to, double step) {
  testing::SyntheticRoad road;
  road.curves.push_back(curve);
  std::vector<RecordedStep> steps;
  for (double s = from; s <= to + 1e-9; s += step) {
    RecordedStep recorded;
    recorded.state.speed = speed;
    recorded.state.yaw_rate = speed * road.curvature(s);
    recorded.state.roll = vehicle::steady_turn_roll(testing::shipped_options().vehicle, speed,
                                                    recorded.state.yaw_rate);
    recorded.road = road.ahead(s);
    steps.push_back(recorded);
  }
  return steps;
}

std::vector<RecordedStep> recorded(const std::string& name) {
  const testing::Curve curve{300.0, 50.0, 60.0, 20.0};
  if (name == "Approach10Hz") return approach(25.0, curve, 0.0, 270.0, 2.5);
  if (name == "Last50m100Hz") return approach(25.0, curve, 250.0, 300.0, 0.25);
  if (name == "Fast36mps")
    return approach(36.0, testing::Curve{300.0, 200.0, 60.0, 40.0}, 0.0, 270.0, 3.6);
  const bool sensor_rate = name.size() > 5 && name.compare(name.size() - 5, 5, "100Hz") == 0;
  if (name.rfind("PastEnvelope", 0) == 0)
    return approach(20.0, testing::Curve{0.0, 60.0, 200.0, 20.0}, 40.0, 80.0,
                    sensor_rate ? 0.2 : 2.0);
  return approach(32.0, testing::Curve{300.0, 60.0, 60.0, 30.0}, 260.0, 290.0,
                  sensor_rate ? 0.32 : 3.2);
}

CwOptions options_for(OcpSolverKind solver) {
  CwOptions options = testing::untimed_options();
  options.planner.solver = solver;
  options.planner.ipopt_fallback = false;
  return options;
}

// Ipopt's converged plans along an approach, once per approach.
struct Reference {
  std::vector<double> cost;
  std::vector<std::vector<double>> u, phi;
};

const Reference& reference(const std::string& name) {
  static std::map<std::string, Reference> cache;
  auto found = cache.find(name);
  if (found != cache.end()) return found->second;
  const CwOptions options = options_for(OcpSolverKind::kIpopt);
  PreviewPlanner planner(options.planner, options.vehicle, options.rider, options.friction);
  Reference r;
  for (const RecordedStep& step : recorded(name)) {
    const PreviewManoeuvre& plan = planner.plan(step.state, step.road);
    r.cost.push_back(plan.cost);
    r.u.push_back(plan.u);
    r.phi.push_back(plan.phi);
  }
  return cache.emplace(name, std::move(r)).first->second;
}

void replay(benchmark::State& bench, const std::string& name, OcpSolverKind solver) {
  const auto steps = recorded(name);
  const Reference& ref = reference(name);
  const CwOptions options = options_for(solver);
  std::vector<double> times, iterations, cost_differences;
  double speed_difference = 0.0, roll_difference = 0.0;
  int not_ok = 0;
  for (auto _ : bench) {
    PreviewPlanner planner(options.planner, options.vehicle, options.rider, options.friction);
    times.clear();
    iterations.clear();
    cost_differences.clear();
    speed_difference = roll_difference = 0.0;
    not_ok = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const PreviewManoeuvre& plan = planner.plan(steps[i].state, steps[i].road);
      times.push_back(plan.solve_time * 1e3);
      iterations.push_back(plan.iterations);
      if (plan.status != PlanStatus::kOk) {
        ++not_ok;
        continue;
      }
      cost_differences.push_back(100.0 * std::abs(plan.cost - ref.cost[i]) / std::abs(ref.cost[i]));
      for (std::size_t k = 0; k < plan.size() && k < ref.u[i].size(); ++k) {
        speed_difference = std::max(speed_difference, std::abs(plan.u[k] - ref.u[i][k]));
        roll_difference = std::max(roll_difference, std::abs(plan.phi[k] - ref.phi[i][k]));
      }
    }
  }
  bench.counters["plans"] = static_cast<double>(times.size());
  bench.counters["cold_ms"] = times.front();
  bench.counters["cold_it"] = iterations.front();
  const std::vector<double> warm_times(times.begin() + 1, times.end());
  const std::vector<double> warm_iterations(iterations.begin() + 1, iterations.end());
  bench.counters["ms_median"] = percentile(warm_times, 0.5);
  bench.counters["ms_p99"] = percentile(warm_times, 0.99);
  bench.counters["ms_max"] = percentile(warm_times, 1.0);
  bench.counters["it_median"] = percentile(warm_iterations, 0.5);
  bench.counters["it_p99"] = percentile(warm_iterations, 0.99);
  bench.counters["it_max"] = percentile(warm_iterations, 1.0);
  bench.counters["not_ok"] = not_ok;
  bench.counters["cost_diff_pct_median"] = percentile(cost_differences, 0.5);
  bench.counters["cost_diff_pct_max"] = percentile(cost_differences, 1.0);
  bench.counters["du_max"] = speed_difference;
  bench.counters["dphi_max"] = roll_difference;
}

void register_all() {
  for (const char* name : {"Approach10Hz", "Last50m100Hz", "Fast36mps", "PastEnvelope", "Adherence",
                           "PastEnvelope100Hz", "Adherence100Hz"}) {
    for (const auto& [label, solver] :
         {std::pair{"Ipopt", OcpSolverKind::kIpopt}, std::pair{"Fast", OcpSolverKind::kFast},
          std::pair{"Rti", OcpSolverKind::kRti}}) {
      const std::string approach_name = name;
      const OcpSolverKind kind = solver;
      benchmark::RegisterBenchmark(
          (std::string(label) + "/" + name).c_str(),
          [approach_name, kind](benchmark::State& bench) { replay(bench, approach_name, kind); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace aras::cw

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  aras::cw::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
