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

// A keyed topic's DDS deadline misses are those of one instance (a function gone): they are
// counted, but the topic is fresh while any instance arrives within the deadline.
TEST(InputMonitor, JudgedByAgeDdsDeadlineEventsAreOnlyCounted) {
  InputMonitor monitor("aras/warning", 0, 2.0, 0.3);
  monitor.on_writers(2);
  monitor.on_sample(kSecond);
  monitor.on_deadline_missed(1);
  const InputStatus one_silent = monitor.status(kSecond + 100'000'000);
  EXPECT_FALSE(one_silent.stale) << one_silent.reason;
  EXPECT_EQ(one_silent.deadline_misses, 1u);
  const InputStatus all_silent = monitor.status(kSecond + 400'000'000);
  EXPECT_TRUE(all_silent.stale);
  EXPECT_EQ(all_silent.reason, "deadline missed: no sample within 0.300 s");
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
  InputStatus fresh{"a", true, false, 0.0, 1, 0, 1, false, "", {}};
  InputStatus awaiting{"b", false, false, 0.5, 0, 0, 0, false, "awaiting first sample", {}};
  InputStatus stale{"c", true, true, 0.5, 1, 1, 0, false, "writer lost", {}};
  EXPECT_EQ(assess_health(HealthState::kOk, "", {fresh}).state, HealthState::kOk);
  EXPECT_EQ(assess_health(HealthState::kOk, "", {fresh, awaiting}).state, HealthState::kStarting);
  const HealthReport degraded = assess_health(HealthState::kOk, "", {fresh, awaiting, stale});
  EXPECT_EQ(degraded.state, HealthState::kDegraded);
  EXPECT_EQ(degraded.reason, "c: writer lost");
  const HealthReport explained =
      assess_health(HealthState::kDegraded, "UNAVAILABLE: c lost", {fresh, stale});
  EXPECT_EQ(explained.state, HealthState::kDegraded);
  EXPECT_EQ(explained.reason, "UNAVAILABLE: c lost; c: writer lost");
  EXPECT_EQ(assess_health(HealthState::kFault, "solver library missing", {stale}).state,
            HealthState::kFault);
}

}  // namespace
}  // namespace aras::runtime

namespace aras::runtime {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

TEST(InstanceTracker, EachInstanceHasItsWriterAndAge) {
  InstanceTracker tracker(0.25);
  tracker.on_sample("ARAS_FUNCTION_CURVE_WARNING", "w1", "cw", 100 * kMs);
  tracker.on_sample("ARAS_FUNCTION_SPEED_ALERT", "w2", "speed_alert", 150 * kMs);
  const auto instances = tracker.instances(200 * kMs);
  ASSERT_EQ(instances.size(), 2u);
  EXPECT_EQ(instances[0].instance, "ARAS_FUNCTION_CURVE_WARNING");
  EXPECT_EQ(instances[0].writer, "cw");
  EXPECT_NEAR(instances[0].age, 0.1, 1e-9);
  EXPECT_EQ(instances[0].writers, 1u);
  EXPECT_EQ(instances[1].writer, "speed_alert");
  // Two functions, one writer each: no conflict.
  EXPECT_EQ(tracker.conflict(200 * kMs), "");
}

TEST(InstanceTracker, TwoLiveWritersOfOneInstanceConflictUntilOneStops) {
  InstanceTracker tracker(0.25);
  tracker.on_sample("ARAS_FUNCTION_CURVE_WARNING", "w1", "cw", 100 * kMs);
  tracker.on_sample("ARAS_FUNCTION_CURVE_WARNING", "w2", "cw", 150 * kMs);
  EXPECT_EQ(tracker.conflict(200 * kMs),
            "2 live writers of instance ARAS_FUNCTION_CURVE_WARNING: cw, cw");
  EXPECT_EQ(tracker.instances(200 * kMs)[0].writers, 2u);
  // w1 falls silent: after the window only w2 is live.
  tracker.on_sample("ARAS_FUNCTION_CURVE_WARNING", "w2", "cw", 500 * kMs);
  EXPECT_EQ(tracker.conflict(500 * kMs), "");
}

TEST(InstanceTracker, AnUnkeyedTopicIsOneInstance) {
  InstanceTracker tracker(0.025);
  tracker.on_sample("", "a", "fusion", 10 * kMs);
  tracker.on_sample("", "b", "fusion", 15 * kMs);
  EXPECT_EQ(tracker.conflict(20 * kMs), "2 live writers of the topic: fusion, fusion");
}

TEST(AssessHealth, AConflictingInputIsAFault) {
  InputMonitor monitor("aras/warning", 0, 2.0);
  monitor.on_sample(kMs);
  monitor.on_conflict("2 live writers of instance ARAS_FUNCTION_CURVE_WARNING: cw, cw");
  const InputStatus status = monitor.status(2 * kMs);
  EXPECT_TRUE(status.stale);
  EXPECT_TRUE(status.conflict);
  const HealthReport report = assess_health(HealthState::kOk, "", {status});
  EXPECT_EQ(report.state, HealthState::kFault);
  EXPECT_EQ(report.reason,
            "aras/warning: 2 live writers of instance ARAS_FUNCTION_CURVE_WARNING: cw, cw");
  monitor.on_conflict("");
  EXPECT_FALSE(monitor.status(3 * kMs).conflict);
}

}  // namespace
}  // namespace aras::runtime
