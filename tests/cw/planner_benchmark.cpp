// Cold and warm solve times over a recorded approach: a rider at 25 m/s (90 km/h) towards a
// 50 m radius curve, planned at 10 Hz from 300 m to 30 m before it with the shipped options.
// Each benchmark run replays the whole approach and reports median, p99 and max of solve time
// and iterations over its plans.
//   build/tests/cw/cw_planner_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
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

std::vector<RecordedStep> record_approach() {
  testing::SyntheticRoad road;
  road.curves.push_back(testing::Curve{300.0, 50.0, 60.0, 20.0});
  std::vector<RecordedStep> steps;
  const double speed = 25.0;
  for (double s = 0.0; s <= 270.0; s += speed * 0.1) {
    RecordedStep step;
    step.state.speed = speed;
    step.road = road.ahead(s);
    steps.push_back(step);
  }
  return steps;
}

void replay(benchmark::State& bench, bool warm, OcpSolverKind solver) {
  CwOptions options = testing::shipped_options();
  options.planner.solver = solver;
  const auto steps = record_approach();
  std::vector<double> times;
  std::vector<double> iterations;
  std::vector<double> comfortable_times;  // plans that stay inside the rider's envelope
  int degraded = 0;
  for (auto _ : bench) {
    PreviewPlanner planner(options.planner, options.vehicle, options.rider, options.friction);
    times.clear();
    iterations.clear();
    comfortable_times.clear();
    degraded = 0;
    for (const auto& step : steps) {
      if (!warm) planner.reset();
      const auto& plan = planner.plan(step.state, step.road);
      times.push_back(plan.solve_time * 1e3);
      const bool comfortable =
          plan.status == PlanStatus::kOk &&
          *std::max_element(plan.envelope_excess.begin(), plan.envelope_excess.end()) < 1e-3;
      if (comfortable) comfortable_times.push_back(plan.solve_time * 1e3);
      iterations.push_back(plan.iterations);
      degraded += plan.status != PlanStatus::kOk;
    }
  }
  bench.counters["plans"] = static_cast<double>(times.size());
  bench.counters["ms_median"] = percentile(times, 0.5);
  bench.counters["ms_p99"] = percentile(times, 0.99);
  bench.counters["ms_max"] = percentile(times, 1.0);
  bench.counters["it_median"] = percentile(iterations, 0.5);
  bench.counters["it_p99"] = percentile(iterations, 0.99);
  bench.counters["it_max"] = percentile(iterations, 1.0);
  bench.counters["not_ok"] = degraded;
  // The rest are approaches the rider can no longer make comfortably (already IMMINENT).
  bench.counters["comfortable_plans"] = static_cast<double>(comfortable_times.size());
  bench.counters["comfortable_ms_p99"] = percentile(comfortable_times, 0.99);
  bench.counters["nodes"] = options.planner.nodes;
}

void BM_ColdSolveOverApproach(benchmark::State& bench) {
  replay(bench, false, OcpSolverKind::kIpopt);
}
void BM_WarmSolveOverApproach(benchmark::State& bench) {
  replay(bench, true, OcpSolverKind::kIpopt);
}
void BM_FastColdSolveOverApproach(benchmark::State& bench) {
  replay(bench, false, OcpSolverKind::kFast);
}
void BM_FastWarmSolveOverApproach(benchmark::State& bench) {
  replay(bench, true, OcpSolverKind::kFast);
}

BENCHMARK(BM_ColdSolveOverApproach)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WarmSolveOverApproach)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastColdSolveOverApproach)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastWarmSolveOverApproach)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aras::cw

BENCHMARK_MAIN();
