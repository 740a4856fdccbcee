// The simulator alone, as fast as it runs: a 2.1 km ride (a 500 m straight, a 200 m radius curve
// of 1 km between clothoids, 600 m straight) at 25 m/s with the constant-speed rider, every
// sensor frame encoded. Reports the real-time factor (simulated over wall time) of the whole
// ride on one thread. A measurement, not a test:
//   build/tests/ridesim/ridesim_benchmark
#include <benchmark/benchmark.h>

#include "aras/ridesim/simulation.hpp"
#include "shipped_config.hpp"
#include "test_road.hpp"

namespace aras::ridesim {
namespace {

void RideTwoKilometres(benchmark::State& state) {
  const std::string road =
      test::write_straight_arc_road("benchmark", 500.0, 1.0 / 200.0, 1000.0, 600.0);
  const Scenario scenario = test::scenario_on(road, 25.0, 2000.0);
  double simulated = 0.0, distance = 0.0;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    Simulation sim(scenario, gateway::testing_support::vehicle_dbc());
    std::vector<gateway::CanFrame> out;
    out.reserve(64);
    for (int step = 1; !sim.ended(); ++step) {
      out.clear();
      sim.advance_to(step * 0.01, out);
      frames += out.size();
    }
    simulated += sim.summary().time;
    distance = sim.summary().distance;
  }
  state.counters["distance_m"] = distance;
  state.counters["frames_per_ride"] =
      static_cast<double>(frames) / static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(RideTwoKilometres)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace aras::ridesim

BENCHMARK_MAIN();
