// The gateway core's cost per received frame (check, E2E, assembly, queue) and per transmitted
// warning (encode, protect), on the vehicle's DBC and the shipped mapping. A measurement, not a
// test: run build/tests/gateway/gateway_benchmark.
#include <benchmark/benchmark.h>

#include "aras/gateway/gateway.hpp"
#include "shipped_config.hpp"

namespace aras::gateway {
namespace {

const Dbc& dbc() { return testing_support::vehicle_dbc(); }
const GatewayMapping& mapping() { return testing_support::shipped_mapping(); }

// Nothing to receive or send: the benchmark hands frames to on_frame() itself.
class NullBus final : public CanBus {
 public:
  bool receive(CanFrame&, int) override { return false; }
  bool send(const CanFrame&) override { return true; }
};

CanFrame frame_of(const std::string& message, E2eProtector& protector) {
  return testing_support::protected_frame(message, {}, protector);
}

// The IMU pair (IMU_Accel, then IMU_Rates completing an aras/sensor/imu sample), taken by the
// node every 8 frames as its 2 ms loop would.
void ReceiveImuFrames(benchmark::State& state) {
  NullBus bus;
  Gateway gateway(dbc(), mapping(), bus, nullptr);
  E2eProtector sender;
  std::vector<TopicSample> samples;
  double now = 1.0;
  std::size_t frames = 0;
  for (auto _ : state) {
    gateway.on_frame(frame_of(frames % 2 ? "IMU_Rates" : "IMU_Accel", sender), now);
    now += 0.005;
    if (++frames % 8 == 0) gateway.take_samples(samples);
  }
  benchmark::DoNotOptimize(samples.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
}
BENCHMARK(ReceiveImuFrames);

void TransmitWarning(benchmark::State& state) {
  NullBus bus;
  Gateway gateway(dbc(), mapping(), bus, nullptr);
  const TransmitMapping* warning = nullptr;
  for (const auto& t : mapping().transmit) {
    if (t.topic->name == "aras/warning") warning = &t;
  }
  const std::vector<double> values(warning->signals.size(), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(gateway.transmit(*warning, values));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(TransmitWarning);

}  // namespace
}  // namespace aras::gateway

BENCHMARK_MAIN();
