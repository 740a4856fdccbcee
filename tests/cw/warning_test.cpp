// The warning behaviours of paper 2.2, each on an approach replayed plan by plan at 10 Hz with the
// shipped configuration: (a) constant speed too high for the curve, (b) a rider already slowing
// as the preview does, (c) the warning clears once the rider's deceleration matches, (e) a
// straight road. (d), the shape of the preview with a positive initial a_x, is in planner_test.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "approach.hpp"
#include "shipped_options.hpp"

namespace aras::cw {
namespace {

using testing::Curve;
using testing::ride;
using testing::Rider;
using testing::SyntheticRoad;

constexpr double kCurveStart = 300.0;  // [m]

SyntheticRoad curve_ahead() {
  SyntheticRoad road;
  road.curves.push_back(Curve{kCurveStart, 50.0, 60.0, 20.0});
  return road;
}

class WarningBehaviour : public ::testing::Test {
 protected:
  CwOptions options_ = testing::untimed_options();
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};
  CurveWarning warning_{options_.warning, options_.rider.ax_brake_max};
};

const testing::ApproachStep* first_warning(const std::vector<testing::ApproachStep>& steps) {
  for (const auto& step : steps) {
    if (step.warning.level == WarningLevel::kCautionary ||
        step.warning.level == WarningLevel::kImminent) {
      return &step;
    }
  }
  return nullptr;
}

void print(const std::vector<testing::ApproachStep>& steps) {
  for (const auto& step : steps) {
    std::printf("d=%6.1f u=%5.2f ax=%5.2f j0=%6.2f level=%s status=%d it=%d\n",
                kCurveStart - step.s, step.state.speed, step.state.accel_x,
                step.warning.initial_jerk, to_string(step.warning.level),
                static_cast<int>(step.plan.status), step.plan.iterations);
  }
}

// (a) 25 m/s (90 km/h) towards a 50 m radius curve, whose comfortable apex speed is about 14 m/s:
// the paper's 2-3 s, and the rider's 1 s response time on top (delayed-response preview).
TEST_F(WarningBehaviour, ConstantSpeedTooFastIsWarnedThreeToFourSecondsBeforeTheCurve) {
  const auto steps = ride(planner_, warning_, curve_ahead(), 0.0, kCurveStart, 25.0, 0.0,
                          Rider::kHoldsAcceleration);
  if (::testing::Test::HasFailure() || std::getenv("ARAS_CW_PRINT")) print(steps);
  const auto* warned = first_warning(steps);
  ASSERT_NE(warned, nullptr) << "no warning before the curve";
  const double distance = kCurveStart - warned->s;
  EXPECT_GE(warned->warning.time_to_curve, 3.0) << "warned only " << distance << " m before";
  EXPECT_LE(warned->warning.time_to_curve, 4.0) << "warned already " << distance << " m before";
  EXPECT_NEAR(warned->warning.distance_to_curve, distance, 1.0);
  EXPECT_EQ(warned->warning.level, WarningLevel::kCautionary) << "CAUTIONARY comes first";
  bool imminent = false;
  for (const auto& step : steps) {
    const double to_curve = kCurveStart - step.s;
    if (to_curve >= 180.0) {
      EXPECT_EQ(step.warning.level, WarningLevel::kNone) << "warned at " << to_curve;
    }
    // 150 to 110 m before, the curve is already inside the horizon (so "no warning" means
    // something) and the plan still sees time to slow comfortably after the rider's response.
    if (to_curve <= 150.0 && to_curve >= 110.0) {
      EXPECT_GE(step.plan.s.back() - step.plan.s.front(), to_curve + 20.0) << "at " << to_curve;
      EXPECT_EQ(step.warning.level, WarningLevel::kNone) << "warned at " << to_curve;
    }
    if (step.warning.level == WarningLevel::kImminent) {
      imminent = true;
      EXPECT_GT(step.s, warned->s) << "IMMINENT before CAUTIONARY";
    }
    EXPECT_NE(step.plan.status, PlanStatus::kFailed);
  }
  EXPECT_TRUE(imminent) << "the warning should become IMMINENT as the curve gets closer";
  EXPECT_LT(warned->warning.recommended_accel, -0.5) << "the advice is to slow down";
  EXPECT_GT(warned->warning.risk_index, 0.0);
}

// (b) The rider slows as the preview does from well before the curve: the same place that warned
// the constant-speed rider gives no warning.
TEST_F(WarningBehaviour, RiderAlreadySlowingAsThePreviewIsNotWarned) {
  const auto steps = ride(planner_, warning_, curve_ahead(), 100.0, kCurveStart, 25.0, 0.0,
                          Rider::kFollowsPreview);
  if (std::getenv("ARAS_CW_PRINT")) print(steps);
  bool slowing_where_warned = false;
  for (const auto& step : steps) {
    EXPECT_EQ(step.warning.level, WarningLevel::kNone)
        << "warned " << kCurveStart - step.s << " m before the curve at a_x " << step.state.accel_x;
    const double distance = kCurveStart - step.s;
    if (distance < 110.0 && distance > 80.0 && step.state.accel_x < -0.5)
      slowing_where_warned = true;
  }
  EXPECT_TRUE(slowing_where_warned) << "the rider should be braking 80-110 m before the curve";
}

// (c) The warned rider starts doing what the preview says: the warning clears within 1 s.
TEST_F(WarningBehaviour, WarningClearsWithinOneSecondOnceTheRiderSlows) {
  const auto steps = ride(planner_, warning_, curve_ahead(), 0.0, kCurveStart, 25.0, 0.0,
                          Rider::kHoldsAcceleration, 0.1, [](const testing::ApproachStep& step) {
                            return step.warning.level != WarningLevel::kNone;
                          });
  if (std::getenv("ARAS_CW_PRINT")) print(steps);
  const auto* warned = first_warning(steps);
  ASSERT_NE(warned, nullptr);
  double cleared_at = -1.0;
  for (const auto& step : steps) {
    if (step.time > warned->time && step.warning.level == WarningLevel::kNone) {
      cleared_at = step.time;
      break;
    }
  }
  ASSERT_GE(cleared_at, 0.0) << "the warning never cleared";
  EXPECT_LE(cleared_at - warned->time, 1.0 + 1e-9);
}

// (e) No curve, no warning, whatever the speed.
TEST_F(WarningBehaviour, StraightRoadNeverWarns) {
  const SyntheticRoad straight;
  for (const double speed : {15.0, 30.0}) {
    planner_.reset();
    const auto steps =
        ride(planner_, warning_, straight, 0.0, 150.0, speed, 0.0, Rider::kHoldsAcceleration, 0.2);
    for (const auto& step : steps) {
      EXPECT_EQ(step.warning.level, WarningLevel::kNone) << "at " << speed << " m/s";
      EXPECT_DOUBLE_EQ(step.warning.distance_to_curve, -1.0);
    }
  }
}

TEST(CurveWarningLogic, FailedPlansHoldTheLevelThenBecomeUnavailable) {
  WarningOptions options;
  CurveWarning warning(options, 4.0);
  PreviewManoeuvre plan;
  plan.resize(3);
  plan.status = PlanStatus::kOk;
  plan.t = {0.0, 0.5, 1.0};
  plan.s = {0.0, 30.0, 60.0};
  plan.j_x = {-6.0, -6.0, -6.0};
  plan.a_x = {-1.0, -2.0, -3.0};  // slowing down for the curve
  RoadAhead road;
  road.distance_to_next_curve = 40.0;  // inside the plan's 60 m
  EXPECT_EQ(warning.update(0.0, plan, 20.0, road).level, WarningLevel::kCautionary);
  EXPECT_EQ(warning.update(0.1, plan, 20.0, road).level, WarningLevel::kImminent);
  EXPECT_DOUBLE_EQ(warning.decision().time_to_curve, 2.0);
  PreviewManoeuvre failed;
  failed.status = PlanStatus::kFailed;
  EXPECT_EQ(warning.update(0.2, failed, 20.0, road).level, WarningLevel::kImminent);
  EXPECT_EQ(warning.update(1.0, failed, 20.0, road).level, WarningLevel::kImminent);
  // 1 s after the last converged plan.
  EXPECT_EQ(warning.update(1.15, failed, 20.0, road).level, WarningLevel::kUnavailable);
  EXPECT_NE(warning.decision().reason.find("no valid preview manoeuvre for"), std::string::npos)
      << warning.decision().reason;
  plan.j_x = {0.0, 0.0, 0.0};
  EXPECT_EQ(warning.update(1.4, plan, 20.0, road).level, WarningLevel::kNone);
}

// A converged plan of three nodes 50 m and 2 s apart at the given speeds, and a road ahead with a
// curve 60 m away, inside it.
PreviewManoeuvre three_node_plan(std::vector<double> speeds) {
  PreviewManoeuvre plan;
  plan.resize(3);
  plan.status = PlanStatus::kOk;
  plan.t = {0.0, 2.0, 4.0};
  plan.s = {0.0, 50.0, 100.0};
  plan.u = std::move(speeds);
  return plan;
}

RoadAhead curve_60_m_ahead() {
  RoadAhead road;
  road.distance_to_next_curve = 60.0;
  return road;
}

// IMMINENT, then the solver keeps overrunning: the shifted plan may hold the level for a while,
// never for ever. One second after the last converged plan the warning is UNAVAILABLE, naming why,
// and stays so through 5 s of degraded plans until a plan converges again.
TEST(CurveWarningLogic, DegradedPlansAgeOutToUnavailable) {
  CurveWarning warning(WarningOptions{}, 4.0);
  PreviewManoeuvre plan = three_node_plan({25.0, 20.0, 15.0});
  plan.j_x = {-6.0, -6.0, -6.0};
  plan.a_x = {-1.0, -2.0, -3.0};
  const RoadAhead road = curve_60_m_ahead();
  warning.update(0.0, plan, 25.0, road);
  ASSERT_EQ(warning.update(0.1, plan, 25.0, road).level, WarningLevel::kImminent);
  plan.status = PlanStatus::kDegraded;
  plan.failure = "the solver ran out of time";
  for (int step = 2; step <= 50; ++step) {
    const double now = 0.1 * step;
    plan.s = {2.0 * now, 50.0, 100.0};  // the vehicle moves on, less than half the plan
    const WarningDecision& d = warning.update(now, plan, 25.0, road);
    if (step < 11) {
      EXPECT_EQ(d.level, WarningLevel::kImminent) << "at " << now << " s: " << d.reason;
      EXPECT_NE(d.reason.find("degraded"), std::string::npos) << d.reason;
    } else {
      EXPECT_EQ(d.level, WarningLevel::kUnavailable) << "at " << now << " s";
      EXPECT_NE(d.reason.find("no converged preview manoeuvre for"), std::string::npos) << d.reason;
    }
  }
  plan.status = PlanStatus::kOk;
  plan.j_x = {0.0, 0.0, 0.0};
  EXPECT_EQ(warning.update(5.2, plan, 25.0, road).level, WarningLevel::kNone);
}

// A shifted plan the vehicle has ridden more than half of is no plan, however recent.
TEST(CurveWarningLogic, ShiftedPlanRiddenPastHalfIsUnavailable) {
  CurveWarning warning(WarningOptions{}, 4.0);
  PreviewManoeuvre plan = three_node_plan({25.0, 25.0, 25.0});
  const RoadAhead road = curve_60_m_ahead();
  EXPECT_EQ(warning.update(0.0, plan, 25.0, road).level, WarningLevel::kNone);
  plan.status = PlanStatus::kDegraded;
  plan.s = {40.0, 50.0, 100.0};
  EXPECT_EQ(warning.update(0.3, plan, 25.0, road).level, WarningLevel::kNone);
  plan.s = {51.0, 60.0, 100.0};
  const WarningDecision& d = warning.update(0.4, plan, 25.0, road);
  EXPECT_EQ(d.level, WarningLevel::kUnavailable);
  EXPECT_NE(d.reason.find("ridden past 50 %"), std::string::npos) << d.reason;
}

// A degraded plan is judged by the braking from the rider's current speed to the plan's speeds
// ahead, as a share of comfortable braking (0.6 CAUTIONARY, 0.75 IMMINENT), not by its stale jerk.
TEST(CurveWarningLogic, DegradedPlanIsJudgedByTheBrakingToItsSpeedsAhead) {
  auto level_for = [](double speed) {
    CurveWarning warning(WarningOptions{}, 4.0);
    PreviewManoeuvre plan = three_node_plan({20.0, 15.0, 15.0});
    const RoadAhead road = curve_60_m_ahead();
    warning.update(0.0, plan, 20.0, road);
    plan.status = PlanStatus::kDegraded;
    return warning.update(0.1, plan, speed, road).level;
  };
  // (u^2 - 15^2) / (2 * 50 m) = 0.6 * 4 m/s^2 at u = 21.56 m/s, 0.75 * 4 at u = 22.91 m/s.
  EXPECT_EQ(level_for(21.4), WarningLevel::kNone);
  EXPECT_EQ(level_for(21.7), WarningLevel::kCautionary);
  EXPECT_EQ(level_for(23.5), WarningLevel::kCautionary) << "one level per step";
  // Its risk index is on the initial jerk's scale: 37.5 % where it gives CAUTIONARY, 62.5 % where
  // it gives IMMINENT (the thresholds' -3 and -5 m/s^3 over -8), as the HMI's intensities expect.
  const auto risk_for = [](double speed) {
    CurveWarning warning(WarningOptions{}, 4.0);
    PreviewManoeuvre plan = three_node_plan({20.0, 15.0, 15.0});
    plan.status = PlanStatus::kDegraded;
    return warning.assess(plan, speed, curve_60_m_ahead()).risk_index;
  };
  EXPECT_NEAR(risk_for(std::sqrt(225.0 + 100.0 * 0.6 * 4.0)), 37.5, 1e-6);
  EXPECT_NEAR(risk_for(std::sqrt(225.0 + 100.0 * 0.75 * 4.0)), 62.5, 1e-6);
}

// The jerk warns of braking. A preview that never asks for less than the present speed (a
// rider accelerating out of one bend into a gentle next one), or that only eases the throttle
// half a second after the response (a curve still seconds away), asks for none: however sharp
// its jerk, no warning. The same jerk from the same positive acceleration into braking for a
// lower speed is warned: null or positive acceleration is no excuse (paper 2.2).
TEST(CurveWarningLogic, APreviewThatAsksForNoBrakingIsNoWarning) {
  CurveWarning warning(WarningOptions{}, 4.0);
  PreviewManoeuvre plan;
  plan.resize(3);
  plan.status = PlanStatus::kOk;
  plan.t = {0.0, 0.5, 1.0};
  plan.s = {0.0, 10.0, 20.0};
  plan.j_x = {-6.0, -6.0, -6.0};
  plan.a_x = {1.2, 0.3, 0.1};  // accelerating out of a bend, less so into the next
  plan.u = {20.0, 20.4, 20.5};
  RoadAhead road;
  road.distance_to_next_curve = 15.0;
  EXPECT_EQ(warning.update(0.0, plan, 20.0, road).level, WarningLevel::kNone);
  plan.u = {20.0, 19.8, 19.6};  // 0.4 m/s below: within min_slowing
  plan.a_x = {1.2, -0.6, -1.0};
  EXPECT_EQ(warning.update(0.1, plan, 20.0, road).level, WarningLevel::kNone);
  plan.u = {20.0, 19.6, 18.9};
  // At 0.9 s (0.5 s, and 0.4 s to take back +1.2 m/s^2 at 3 m/s^3) -0.32 m/s^2: easing off.
  plan.a_x = {1.2, 0.0, -0.4};
  EXPECT_EQ(warning.update(0.2, plan, 20.0, road).level, WarningLevel::kNone);
  plan.a_x = {1.2, -0.6, -1.0};
  EXPECT_EQ(warning.update(0.3, plan, 20.0, road).level, WarningLevel::kCautionary)
      << "the same jerk from +1.2 m/s^2 into braking for a lower speed";
}

TEST(CurveWarningLogic, HysteresisAndHoldKeepTheLevelFromChattering) {
  WarningOptions options;  // cautionary -3, hysteresis 1, hold 0.5 s
  CurveWarning warning(options, 4.0);
  PreviewManoeuvre plan;
  plan.resize(2);
  plan.status = PlanStatus::kOk;
  plan.t = {0.0, 1.0};
  plan.s = {0.0, 20.0};
  plan.a_x = {-1.0, -1.0};  // slowing down for the curve, enough for it: no episode to hold
  plan.u = {20.0, 19.0};
  RoadAhead road;
  road.distance_to_next_curve = 15.0;
  auto level_at = [&](double now, double jerk) {
    plan.j_x = {jerk, jerk};
    return warning.update(now, plan, 20.0, road).level;
  };
  EXPECT_EQ(level_at(0.0, -3.1), WarningLevel::kCautionary);
  EXPECT_EQ(level_at(0.6, -2.5), WarningLevel::kCautionary) << "inside the hysteresis band";
  EXPECT_EQ(level_at(0.7, -2.9), WarningLevel::kCautionary);
  EXPECT_EQ(level_at(0.8, -1.5), WarningLevel::kNone) << "past the band and the hold time";
  EXPECT_EQ(level_at(0.9, -3.2), WarningLevel::kCautionary);
  EXPECT_EQ(level_at(1.0, 0.0), WarningLevel::kCautionary) << "held for 0.5 s";
  EXPECT_EQ(level_at(1.5, 0.0), WarningLevel::kNone);
}

}  // namespace
}  // namespace aras::cw
