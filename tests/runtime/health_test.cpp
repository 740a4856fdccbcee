#include "aras/runtime/health.hpp"

#include <gtest/gtest.h>

namespace aras::runtime {
namespace {

constexpr std::uint64_t kSecond = 1'000'000'000ULL;

TEST(InputMonitor, AwaitingThenStaleAfterStartupTimeout) {
  InputMonitor monitor("aras/sensor/imu", 10 * kSecond, 2.0);
  EXPECT_FALSE(monitor.status(11 * kSecond).stale);
  EXPECT_FALSE(monitor.status(11 * kSecond).received);
  const InputStatus late = monitor.status(12 * kSecond + 1);
  EXPECT_TRUE(late.stale);
  EXPECT_NE(late.reason.find("start-up timeout"), std::string::npos);
}

TEST(InputMonitor, DeadlineMissMakesStaleUntilNextSample) {
  InputMonitor monitor("aras/sensor/imu", 0, 2.0);
  monitor.on_writers(1);
  monitor.on_sample(kSecond);
  EXPECT_TRUE(monitor.fresh(kSecond + 5'000'000));
  monitor.on_deadline_missed(1);
  const InputStatus missed = monitor.status(kSecond + 30'000'000);
  EXPECT_TRUE(missed.stale);
  EXPECT_EQ(missed.reason, "deadline missed");
  EXPECT_EQ(missed.deadline_misses, 1u);
  EXPECT_NEAR(missed.age, 0.030, 1e-9);
  monitor.on_sample(kSecond + 40'000'000);
  EXPECT_TRUE(monitor.fresh(kSecond + 41'000'000));
  EXPECT_EQ(monitor.status(kSecond + 41'000'000).samples, 2u);
}

TEST(InputMonitor, WriterLossIsStaleEvenWithoutDeadline) {
  InputMonitor monitor("aras/health", 0, 2.0);
  monitor.on_writers(1);
  monitor.on_sample(kSecond);
  monitor.on_writers(0);
  const InputStatus lost = monitor.status(kSecond);
  EXPECT_TRUE(lost.stale);
  EXPECT_EQ(lost.reason, "writer lost");
}

TEST(AssessHealth, StaleInputDegradesAndAwaitingInputIsStarting) {
  InputStatus fresh{"a", true, false, 0.0, 1, 0, 1, ""};
  InputStatus awaiting{"b", false, false, 0.5, 0, 0, 0, "awaiting first sample"};
  InputStatus stale{"c", true, true, 0.5, 1, 1, 0, "writer lost"};
  EXPECT_EQ(assess_health(HealthState::kOk, "", {fresh}).state, HealthState::kOk);
  EXPECT_EQ(assess_health(HealthState::kOk, "", {fresh, awaiting}).state, HealthState::kStarting);
  const HealthReport degraded = assess_health(HealthState::kOk, "", {fresh, awaiting, stale});
  EXPECT_EQ(degraded.state, HealthState::kDegraded);
  EXPECT_EQ(degraded.reason, "c: writer lost");
  EXPECT_EQ(assess_health(HealthState::kFault, "solver library missing", {stale}).state,
            HealthState::kFault);
}

}  // namespace
}  // namespace aras::runtime
