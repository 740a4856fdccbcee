// The planning step the aras-cw node runs, driven directly: which inputs it refuses and why, the
// plan's own s axis, the road ahead moved to where the vehicle is, and the health verdict.
#include <gtest/gtest.h>

#include <cstdint>

#include "aras/cw/curve_warning_function.hpp"
#include "shipped_options.hpp"
#include "synthetic_road.hpp"

namespace aras::cw {
namespace {

using runtime::HealthState;

constexpr std::uint64_t kMs = 1'000'000;  // [ns]
constexpr double kRamp = 1e-5;            // curvature growth along the test road [1/m^2]

// Solve caps no test machine reaches: a 0.5 Hz plan rate leaves warm solves 1.6 s.
CwOptions step_options() {
  CwOptions options = testing::untimed_options();
  options.plan_rate = 0.5;
  return options;
}

StateInput state_at(std::uint64_t stamp_ns, double speed = 20.0) {
  StateInput in;
  in.freshness.fresh = true;
  in.valid = true;
  in.stamp_ns = stamp_ns;
  in.state.speed = speed;
  return in;
}

// `length` metres every metre, curvature kappa_i = kRamp * i (gentle, but its value tells where
// the plan started on it), and a curve announced 150 m ahead.
RoadInput road_at(std::uint64_t stamp_ns, int length = 400) {
  RoadInput in;
  in.freshness.fresh = true;
  in.valid = true;
  in.stamp_ns = stamp_ns;
  for (int i = 0; i <= length; ++i) {
    in.ahead.kappa.push_back(kRamp * i);
    in.ahead.b_left.push_back(1.75);
    in.ahead.b_right.push_back(-1.75);
  }
  in.ahead.distance_to_next_curve = 150.0;
  return in;
}

void expect_unavailable(const StepOutput& out, const std::string& reason) {
  EXPECT_EQ(out.plan, nullptr);
  EXPECT_EQ(out.warning.level, WarningLevel::kUnavailable);
  EXPECT_EQ(out.warning.reason, reason);
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  EXPECT_EQ(out.health.reason, reason);
}

TEST(PlanningStep, StaleOrInvalidInputsAreUnavailableNamingTheTopic) {
  CurveWarningFunction function(step_options());
  StateInput state = state_at(1000 * kMs);
  state.freshness = {false, "deadline missed"};
  expect_unavailable(function.step(1.0, state, road_at(1000 * kMs)),
                     "aras/state/vehicle: deadline missed");
  RoadInput road = road_at(1000 * kMs);
  road.freshness = {false, "no sample within the start-up timeout"};
  expect_unavailable(function.step(1.1, state_at(1000 * kMs), road),
                     "aras/road/ahead: no sample within the start-up timeout");
  state = state_at(1000 * kMs);
  state.valid = false;
  expect_unavailable(function.step(1.2, state, road_at(1000 * kMs)),
                     "aras/state/vehicle: fusion reports an invalid state");
}

// The node solves on its worker; an input lost meanwhile (the gateway killed during a solve)
// must not let the finished plan speak for the moment the loss was already known.
TEST(PlanningStep, AnInputLostDuringTheSolveMakesItsResultUnavailable) {
  CurveWarningFunction function(step_options());
  StepOutput out = function.step(1.0, state_at(1000 * kMs), road_at(1000 * kMs));
  ASSERT_NE(out.warning.level, WarningLevel::kUnavailable) << out.warning.reason;
  ASSERT_TRUE(function.prepare(state_at(1100 * kMs), road_at(1100 * kMs), out));
  function.plan();
  StateInput lost = state_at(1100 * kMs);
  lost.freshness = {false, "writer lost"};
  out = function.finish(1.1, lost, road_at(1100 * kMs));
  ASSERT_NE(out.plan, nullptr);  // published as the preview it is
  EXPECT_EQ(out.warning.level, WarningLevel::kUnavailable);
  EXPECT_EQ(out.warning.reason, "aras/state/vehicle: writer lost");
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  // The plan itself stands: judged on when the state is back, during the next solve.
  out = function.overrun(1.2, state_at(1200 * kMs), road_at(1100 * kMs));
  EXPECT_NE(out.warning.level, WarningLevel::kUnavailable) << out.warning.reason;
}

TEST(PlanningStep, InvalidRoadIsOffTheMap) {
  CurveWarningFunction function(step_options());
  RoadInput road = road_at(1000 * kMs);
  road.valid = false;
  const StepOutput out = function.step(1.0, state_at(1000 * kMs), road);
  expect_unavailable(out, "aras/road/ahead: invalid (off the map or no vehicle state)");
  EXPECT_FALSE(out.dropped) << "an invalid road ahead is not malformed";
}

TEST(PlanningStep, InconsistentRoadArraysAreCountedAndUnavailable) {
  CurveWarningFunction function(step_options());
  const std::string reason = "aras/road/ahead: inconsistent sample arrays or spacing";
  RoadInput road = road_at(1000 * kMs);
  road.ahead.b_left.pop_back();
  StepOutput out = function.step(1.0, state_at(1000 * kMs), road);
  expect_unavailable(out, reason);
  EXPECT_TRUE(out.dropped);
  road = road_at(1000 * kMs);
  road.ahead.spacing = 0.0;
  out = function.step(1.1, state_at(1000 * kMs), road);
  expect_unavailable(out, reason);
  EXPECT_TRUE(out.dropped);
  road = road_at(1000 * kMs, 0);  // a single sample
  out = function.step(1.2, state_at(1000 * kMs), road);
  expect_unavailable(out, reason);
  EXPECT_TRUE(out.dropped);
}

TEST(PlanningStep, RiddenDistanceIntegratesSpeedOverStateStamps) {
  CurveWarningFunction function(step_options());
  auto plan_start = [&](double now, std::uint64_t stamp, double speed) {
    const StepOutput out = function.step(now, state_at(stamp, speed), road_at(0));
    EXPECT_NE(out.plan, nullptr);
    return out.plan != nullptr ? out.plan->s.front() : -1.0;
  };
  EXPECT_DOUBLE_EQ(plan_start(1.0, 1000 * kMs, 20.0), 0.0) << "the axis starts at the first state";
  EXPECT_NEAR(plan_start(1.1, 1100 * kMs, 20.0), 2.0, 1e-9);
  EXPECT_NEAR(plan_start(1.2, 1100 * kMs, 20.0), 2.0, 1e-9) << "the same state again";
  EXPECT_NEAR(plan_start(1.3, 1350 * kMs, 10.0), 4.5, 1e-9) << "the newer sample's speed";
  // A step that cannot plan does not lose the distance ridden meanwhile.
  RoadInput off_map = road_at(0);
  off_map.valid = false;
  function.step(1.4, state_at(1450 * kMs, 10.0), off_map);
  EXPECT_NEAR(plan_start(1.5, 1550 * kMs, 10.0), 6.5, 1e-9);
}

TEST(PlanningStep, RoadAheadMovesOnBySpeedTimesTheStampDifference) {
  CurveWarningFunction function(step_options());
  // The road ahead was matched from the state 0.5 s before the one planned from: 10 m behind.
  const StepOutput out = function.step(2.0, state_at(2000 * kMs, 20.0), road_at(1500 * kMs));
  ASSERT_NE(out.plan, nullptr);
  // The first node's curvature is the road's mean over its half step ahead.
  const double ds = out.plan->s[1] - out.plan->s[0];
  EXPECT_NEAR(out.plan->kappa.front(), kRamp * (10.0 + 0.25 * ds), 1e-12);
  EXPECT_NEAR(out.warning.distance_to_curve, 140.0, 1e-9);
  EXPECT_NEAR(out.warning.time_to_curve, 7.0, 1e-9);
}

TEST(PlanningStep, RoadAheadMovesOnAtMostHalfItsLength) {
  CurveWarningFunction function(step_options());
  // 10 s old at 20 m/s would be 200 m: the whole road ahead. Half of it, 100 m, is kept.
  const StepOutput out = function.step(11.0, state_at(11000 * kMs, 20.0), road_at(1000 * kMs, 200));
  ASSERT_NE(out.plan, nullptr);
  const double ds = out.plan->s[1] - out.plan->s[0];
  EXPECT_NEAR(out.plan->kappa.front(), kRamp * (100.0 + 0.25 * ds), 1e-12);
  EXPECT_NEAR(out.warning.distance_to_curve, 50.0, 1e-9);
}

TEST(PlanningStep, HealthIsOkOnAPlanAndDegradedOnAFailedOne) {
  CwOptions options = step_options();
  options.planner.max_cold_solve_time = 1e-9;  // every cold solve overruns: no plan at all
  CurveWarningFunction function(options);
  const StepOutput out = function.step(1.0, state_at(1000 * kMs), road_at(1000 * kMs));
  ASSERT_NE(out.plan, nullptr);
  EXPECT_EQ(out.plan->status, PlanStatus::kFailed);
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  EXPECT_EQ(out.health.reason, "no valid preview manoeuvre");
  // Nothing was held: no plan is UNAVAILABLE at once, never a NONE that means "no time".
  EXPECT_EQ(out.warning.level, WarningLevel::kUnavailable);
  EXPECT_EQ(out.warning.reason, "no valid preview manoeuvre: the solver ran out of time");
}

TEST(PlanningStep, HealthIsDegradedOnADegradedPlan) {
  CwOptions options = step_options();
  options.planner.max_solve_time = 1e-9;  // every warm solve overruns: the last plan, shifted
  CurveWarningFunction function(options);
  StepOutput out = function.step(1.0, state_at(1000 * kMs), road_at(1000 * kMs));
  ASSERT_NE(out.plan, nullptr);
  EXPECT_EQ(out.plan->status, PlanStatus::kOk);
  EXPECT_EQ(out.health.state, HealthState::kOk);
  EXPECT_EQ(out.health.reason, "");
  out = function.step(1.1, state_at(1100 * kMs), road_at(1100 * kMs));
  ASSERT_NE(out.plan, nullptr);
  EXPECT_EQ(out.plan->status, PlanStatus::kDegraded);
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  EXPECT_EQ(out.health.reason, "solver overran or failed: last plan shifted");
}

// The solve is still running when the next period comes (the node's worker): the rider is judged
// on the last plan moved to where the vehicle is, so that a too-fast rider is warned whatever the
// solver's delay, and a second after the last plan the function says it cannot judge.
TEST(PlanningStep, OverrunJudgesTheRiderOnTheLastPlanUntilItAgesOut) {
  CurveWarningFunction function(step_options());
  testing::SyntheticRoad road;
  road.curves.push_back(testing::Curve{60.0, 50.0, 60.0, 20.0});
  auto road_input = [&](std::uint64_t stamp_ns, double s) {
    RoadInput in;
    in.freshness.fresh = true;
    in.valid = true;
    in.stamp_ns = stamp_ns;
    in.ahead = road.ahead(s);
    return in;
  };
  // 25 m/s, 60 m before a 50 m radius curve (comfortable apex ~14 m/s): the plan brakes.
  StepOutput out = function.step(1.0, state_at(1000 * kMs, 25.0), road_input(1000 * kMs, 0.0));
  ASSERT_EQ(out.plan->status, PlanStatus::kOk);
  // The rider keeps 25 m/s while the next solve runs; the road ahead was last matched at 1.0 s.
  bool warned = false;
  for (int step = 1; step <= 12; ++step) {
    const std::uint64_t stamp = (1000 + 100 * step) * kMs;
    out = function.overrun(1.0 + 0.1 * step, state_at(stamp, 25.0), road_input(1000 * kMs, 0.0));
    EXPECT_EQ(out.plan, nullptr);
    EXPECT_EQ(out.health.state, HealthState::kDegraded);
    if (step < 10) {
      EXPECT_NE(out.warning.level, WarningLevel::kUnavailable) << "step " << step;
      EXPECT_NE(out.warning.reason.find("preview degraded"), std::string::npos)
          << out.warning.reason;
      warned = warned || out.warning.level != WarningLevel::kNone;
    } else {
      EXPECT_EQ(out.warning.level, WarningLevel::kUnavailable) << "step " << step;
    }
  }
  EXPECT_TRUE(warned) << "the too-fast rider was never warned during the overrun";
}

}  // namespace
}  // namespace aras::cw
