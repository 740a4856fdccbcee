// The clock modes, simulated freshness and the lockstep bookkeeping, without DDS.
#include "aras/runtime/clock.hpp"

#include <gtest/gtest.h>

#include "aras/runtime/health.hpp"
#include "aras/runtime/lockstep.hpp"

namespace aras::runtime {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

TEST(Clock, WallIsMonotonicAndRealtimeIsCalendarTime) {
  Clock clock;
  EXPECT_FALSE(clock.simulated());
  const std::uint64_t a = clock.now_ns();
  const std::uint64_t b = clock.now_ns();
  EXPECT_LE(a, b);
  EXPECT_GT(a, 0u);
  EXPECT_GT(realtime_ns(), 1'700'000'000ull * 1'000'000'000ull);  // after November 2023
}

TEST(Clock, SimulatedTimeIsTheStepsAndNeverGoesBack) {
  Clock clock(ClockMode::kLockstep);
  EXPECT_TRUE(clock.simulated());
  EXPECT_EQ(clock.now_ns(), 0u);
  clock.advance_to(250 * kMs);
  EXPECT_EQ(clock.now_ns(), 250 * kMs);
  EXPECT_DOUBLE_EQ(clock.now(), 0.25);
  clock.advance_to(100 * kMs);
  EXPECT_EQ(clock.now_ns(), 250 * kMs);
}

TEST(Clock, ModesParseFromConfigurationButOwnerDoesNot) {
  ClockMode mode = ClockMode::kWall;
  EXPECT_TRUE(parse_clock_mode("sim", mode));
  EXPECT_EQ(mode, ClockMode::kSim);
  EXPECT_TRUE(parse_clock_mode("lockstep", mode));
  EXPECT_EQ(mode, ClockMode::kLockstep);
  EXPECT_TRUE(parse_clock_mode("wall", mode));
  EXPECT_EQ(mode, ClockMode::kWall);
  EXPECT_FALSE(parse_clock_mode("owner", mode));
  EXPECT_FALSE(parse_clock_mode("Wall", mode));
  EXPECT_EQ(mode, ClockMode::kWall);
}

TEST(Clock, SimulatedTimersTickOnTheirGridWhateverTheStart) {
  EXPECT_EQ(next_on_grid(0, 100 * kMs), 100 * kMs);
  EXPECT_EQ(next_on_grid(30 * kMs, 100 * kMs), 100 * kMs);
  EXPECT_EQ(next_on_grid(100 * kMs, 100 * kMs), 200 * kMs);
  EXPECT_EQ(next_on_grid(199 * kMs, 100 * kMs), 200 * kMs);
}

TEST(SimulatedFreshness, AgeAgainstTheTopicDeadlineOnTheNodesClock) {
  InputMonitor monitor("aras/state/vehicle", 1000 * kMs, 2.0, 0.025);
  EXPECT_FALSE(monitor.status(1500 * kMs).stale);  // awaiting, within the start-up timeout
  EXPECT_TRUE(monitor.status(3001 * kMs).stale);
  monitor.on_sample(3010 * kMs);
  EXPECT_FALSE(monitor.status(3030 * kMs).stale);
  const InputStatus late = monitor.status(3040 * kMs);
  EXPECT_TRUE(late.stale);
  EXPECT_EQ(late.reason, "deadline missed: no sample within 0.025 s");
  // The reason does not change with the age, so that health is not republished every step.
  EXPECT_EQ(monitor.status(9000 * kMs).reason, late.reason);
  monitor.on_sample(9000 * kMs);
  EXPECT_FALSE(monitor.status(9010 * kMs).stale);
}

TEST(SimulatedFreshness, StartupTimeoutCountsFromTheFirstStep) {
  InputMonitor monitor("aras/road/ahead", 0, 2.0, 0.25);
  monitor.restart(50'000 * kMs);
  EXPECT_FALSE(monitor.status(51'000 * kMs).stale);
  EXPECT_TRUE(monitor.status(52'500 * kMs).stale);
}

TEST(WallFreshness, WithoutADeadlineTheMonitorLeavesStalenessToDds) {
  InputMonitor monitor("aras/sensor/imu", 0, 2.0);
  monitor.on_sample(10 * kMs);
  EXPECT_FALSE(monitor.status(60'000 * kMs).stale);
  monitor.on_deadline_missed(1);
  EXPECT_EQ(monitor.status(60'000 * kMs).reason, "deadline missed");
}

TEST(StepMarks, DeliverWhatWasPublishedBeforeTheStepAndHoldTheRest) {
  const StepMarks marks({{"road", "aras/road/ahead", 7}, {"cw", "aras/warning", 0}});
  EXPECT_TRUE(marks.published_before("road", "aras/road/ahead", 7));
  EXPECT_FALSE(marks.published_before("road", "aras/road/ahead", 8));
  // A participant's writer with nothing published yet: its first sample is the next step's.
  EXPECT_FALSE(marks.published_before("cw", "aras/warning", 1));
  // Not a lockstep participant's writer: delivered as it comes.
  EXPECT_TRUE(marks.published_before("aras-topic", "aras/warning", 99));
  ASSERT_EQ(marks.on_topic("aras/road/ahead").size(), 1u);
  EXPECT_EQ(marks.on_topic("aras/road/ahead")[0].sequence_number, 7u);
}

TEST(LockstepBarrier, WaitsForExpectedJoinsThenEveryParticipantsAck) {
  LockstepBarrier barrier({"road", "cw"});
  EXPECT_EQ(barrier.not_joined(), (std::vector<std::string>{"road", "cw"}));
  barrier.on_ack("cw", 0, {{"cw", "aras/warning", 0}});
  barrier.on_ack("feeder", 0, {});  // not expected, joins anyway
  EXPECT_EQ(barrier.not_joined(), std::vector<std::string>{"road"});
  barrier.on_ack("road", 0, {{"road", "aras/road/ahead", 0}});
  EXPECT_TRUE(barrier.not_joined().empty());

  barrier.begin(1);
  EXPECT_EQ(barrier.not_done(1), (std::vector<std::string>{"cw", "feeder", "road"}));
  barrier.on_ack("road", 1, {{"road", "aras/road/ahead", 1}});
  barrier.on_ack("cw", 1, {{"cw", "aras/warning", 0}});
  barrier.on_ack("cw", 0, {});  // a repeated join never goes back
  EXPECT_EQ(barrier.not_done(1), std::vector<std::string>{"feeder"});
  barrier.on_ack("feeder", 1, {});
  EXPECT_TRUE(barrier.not_done(1).empty());
  const StepMarks marks(barrier.marks());
  EXPECT_TRUE(marks.published_before("road", "aras/road/ahead", 1));
  EXPECT_FALSE(marks.published_before("road", "aras/road/ahead", 2));
}

TEST(LockstepBarrier, ALateJoinerTakesPartFromTheNextStep) {
  LockstepBarrier barrier({});
  barrier.begin(5);
  barrier.on_ack("hmi", 0, {});
  EXPECT_TRUE(barrier.not_done(5).empty());
  EXPECT_EQ(barrier.not_done(6), std::vector<std::string>{"hmi"});
}

TEST(LockstepBarrier, NamesAreJoinedForMessages) {
  EXPECT_EQ(join_names({"cw"}), "cw");
  EXPECT_EQ(join_names({"cw", "road"}), "cw and road");
  EXPECT_EQ(join_names({"cw", "road", "hmi"}), "cw, road and hmi");
}

}  // namespace
}  // namespace aras::runtime
