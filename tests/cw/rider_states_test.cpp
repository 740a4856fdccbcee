// The curve warning in the states a real rider is in (issue "Curve Warning: right in every state"):
// a rider already doing what the curve needs is not warned, being past the envelope on a straight
// is not a curve warning, a plan that cannot stay inside adherence is IMMINENT and says so, a
// biased roll neither breaks the solve nor moves the initial jerk by the hysteresis, and
// approaches from walking pace to 36 m/s converge plan after plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "approach.hpp"
#include "shipped_options.hpp"

namespace aras::cw {
namespace {

using testing::Curve;
using testing::SyntheticRoad;

// The shipped map's curve: a 30 m clothoid into a 60 m radius arc of 60 m, from s = 300.
constexpr double kCurveStart = 300.0;  // [m]
SyntheticRoad shipped_curve() {
  SyntheticRoad road;
  road.curves.push_back(Curve{kCurveStart, 60.0, 60.0, 30.0});
  return road;
}

class RiderStates : public ::testing::Test {
 protected:
  // One cold plan from `state` at `s`, steady on the road's curvature unless the state says
  // otherwise, judged on its own (no history).
  WarningDecision judge(const SyntheticRoad& road, double s, VehicleState state,
                        bool steady = true) {
    if (steady) {
      state.yaw_rate = state.speed * road.curvature(s);
      state.roll = vehicle::steady_turn_roll(options_.vehicle, state.speed, state.yaw_rate);
    }
    planner_.reset();
    plan_ = planner_.plan(state, road.ahead(s));
    EXPECT_EQ(plan_.status, PlanStatus::kOk) << "at s " << s << ", " << state.speed << " m/s";
    return warning_.assess(plan_, state.speed, road.ahead(s));
  }

  static VehicleState riding(double speed, double accel = 0.0) {
    VehicleState state;
    state.speed = speed;
    state.accel_x = accel;
    return state;
  }

  CwOptions options_ = testing::untimed_options();
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};
  CurveWarning warning_{options_.warning, options_.rider.ax_brake_max};
  PreviewManoeuvre plan_;
};

// 64 m before the curve at 25 m/s, braking at, just past and well past the comfortable 4 m/s^2:
// the plan asks to brake less (a positive initial jerk), so there is nothing to warn about.
TEST_F(RiderStates, RiderAlreadyBrakingEnoughForTheCurveIsNotWarned) {
  for (const double accel : {-3.9, -4.3, -5.0}) {
    const WarningDecision d = judge(shipped_curve(), kCurveStart - 64.0, riding(25.0, accel));
    EXPECT_EQ(d.level, WarningLevel::kNone) << "braking at " << accel << ": " << d.reason;
    EXPECT_GT(d.initial_jerk, 0.0) << "braking at " << accel;
    EXPECT_LT(d.recommended_accel, 0.0) << "still slowing, at " << accel;
  }
}

// Mid-arc at a steady 4.32 m/s^2 (8 % past the envelope's 4): the plan keeps it, no warning.
TEST_F(RiderStates, SteadyCorneringThePlanKeepsIsNotWarned) {
  const double speed = std::sqrt(4.32 * 60.0);
  const WarningDecision d = judge(shipped_curve(), kCurveStart + 60.0, riding(speed));
  EXPECT_EQ(d.level, WarningLevel::kNone) << d.reason;
  EXPECT_NEAR(d.initial_jerk, 0.0, 1.0);
}

// No curve in the horizon: hard braking or accelerating is no curve warning, but being past the
// envelope is said in the reason.
TEST_F(RiderStates, BrakingOrAcceleratingHardOnAStraightIsNoCurveWarning) {
  const SyntheticRoad straight;
  for (const double accel : {-4.5, 3.0}) {
    const WarningDecision d = judge(straight, 0.0, riding(20.0, accel));
    EXPECT_EQ(d.level, WarningLevel::kNone) << "a_x " << accel << ": " << d.reason;
    EXPECT_NE(d.reason.find("no curve in the"), std::string::npos) << d.reason;
  }
  EXPECT_EQ(judge(straight, 0.0, riding(20.0, 1.0)).reason, "") << "inside the envelope";
}

// 32 m/s, 14 m before a curve whose comfortable speed is 15 m/s: no plan stays inside the friction
// ellipse, which is its own constraint (not the envelope's slack): IMMINENT, with that reason.
TEST_F(RiderStates, PlanThatCannotStayInsideAdherenceIsImminentWithThatReason) {
  const WarningDecision d = judge(shipped_curve(), kCurveStart - 14.0, riding(32.0));
  EXPECT_EQ(d.level, WarningLevel::kImminent);
  EXPECT_NE(d.reason.find("tyre adherence"), std::string::npos) << d.reason;
  // Whatever the envelope excess, the friction ellipse is exceeded only by the adherence slack.
  for (std::size_t k = 0; k < plan_.size(); ++k) {
    const double a_y = plan_.u[k] * plan_.omega_psi[k];
    const double ellipse = std::pow(plan_.a_x[k] / options_.friction.ax_max, 2) +
                           std::pow(a_y / options_.friction.ay_max, 2);
    EXPECT_LE(ellipse, 1.0 + plan_.adherence_excess[k] + 1e-6) << "node " << k;
  }
}

// Roll measured 0.1 rad off (hang-off, IMU mounting, fusion), in steady cornering and on the
// straight 3 s before a curve, at 5, 10, 20 and 25 m/s: the plan converges and its initial jerk
// moves by less than the warning's hysteresis.
TEST_F(RiderStates, RollBiasOfATenthOfARadianNeitherBreaksThePlanNorMovesTheWarning) {
  for (const double speed : {5.0, 10.0, 20.0, 25.0}) {
    double worst = 0.0;
    SyntheticRoad road;
    const double radius = speed * speed / 3.0;  // 3 m/s^2 of steady lateral acceleration
    road.curves.push_back(Curve{3.0 * speed, radius, 2.0 * speed, speed});
    for (const double s : {0.0, 3.0 * speed + 1.5 * speed}) {  // before the curve, in the arc
      VehicleState state = riding(speed);
      state.yaw_rate = speed * road.curvature(s);
      state.roll = vehicle::steady_turn_roll(options_.vehicle, speed, state.yaw_rate);
      const double unbiased = judge(road, s, state, false).initial_jerk;
      for (const double bias : {-0.1, 0.1}) {
        VehicleState biased = state;
        biased.roll += bias;
        const double jerk = judge(road, s, biased, false).initial_jerk;
        worst = std::max(worst, std::abs(jerk - unbiased));
        EXPECT_LT(std::abs(jerk - unbiased), options_.warning.hysteresis)
            << speed << " m/s at s " << s << ", roll bias " << bias << ": " << unbiased << " -> "
            << jerk;
      }
    }
    std::printf("%.0f m/s: roll bias +-0.1 rad moves the initial jerk by up to %.2f m/s^3\n", speed,
                worst);
  }
}

// 120 m before a 40 m clothoid into a 50 m radius curve, at 15 m/s and accelerating at 1 m/s^2:
// the horizon (10 s at this speed) ends 30 m into the clothoid. There the plan is steady on the
// road, yawing as the lane's curvature asks at that speed, inside the rider's envelope, and no
// faster than lets the rider slow comfortably for the arc beyond (it used to end there at
// 22.7 m/s, yawing at half the curve's rate, 7.4 m/s^2 short of following it).
TEST_F(RiderStates, HorizonEndsSteadyOnTheRoadAndReadyForWhatLiesBeyond) {
  SyntheticRoad road;
  road.curves.push_back(Curve{120.0, 50.0, 60.0, 40.0});
  const WarningDecision d = judge(road, 0.0, riding(15.0, 1.0));
  const std::size_t last = plan_.size() - 1;
  const double arc_comfortable = std::sqrt(options_.planner.envelope_use * 4.0 * 50.0);
  const double to_arc = 160.0 - plan_.s[last];
  EXPECT_LE(plan_.u[last], std::sqrt(arc_comfortable * arc_comfortable + 2.0 * 4.0 * to_arc));
  EXPECT_NEAR(plan_.omega_psi[last], plan_.u[last] * plan_.kappa[last], 1e-6);
  const double a_y = plan_.u[last] * plan_.omega_psi[last];
  EXPECT_LE(envelope_use(options_.rider, plan_.a_x[last], a_y), 1.0 + 1e-3);
  EXPECT_LE(*std::max_element(plan_.envelope_excess.begin(), plan_.envelope_excess.end()), 1e-3);
  EXPECT_EQ(d.level, WarningLevel::kNone) << d.reason;
}

// At walking pace, in town and at 36 m/s towards a curve too fast for it, every plan of the
// approach converges (warm-started, 10 Hz); below warning.min_speed the level is NONE with the
// reason.
TEST_F(RiderStates, ApproachesFromWalkingPaceTo36MetresPerSecondConverge) {
  struct Case {
    double speed, radius, distance;  // [m/s], [m], [m]
  };
  for (const Case c : {Case{2.0, 10.0, 30.0}, Case{5.0, 20.0, 60.0}, Case{36.0, 200.0, 300.0}}) {
    SyntheticRoad road;
    road.curves.push_back(Curve{c.distance, c.radius, 40.0, 20.0});
    planner_.reset();
    CurveWarning warning(options_.warning, options_.rider.ax_brake_max);
    const auto steps = testing::ride(planner_, warning, road, 0.0, c.distance, c.speed, 0.0,
                                     testing::Rider::kHoldsAcceleration);
    for (const auto& step : steps) {
      ASSERT_EQ(step.plan.status, PlanStatus::kOk) << c.speed << " m/s, " << c.distance - step.s
                                                   << " m before the curve: " << step.plan.failure;
      if (c.speed < options_.warning.min_speed) {
        EXPECT_EQ(step.warning.level, WarningLevel::kNone);
        EXPECT_NE(step.warning.reason.find("does not judge"), std::string::npos);
      }
    }
    // Steps of at most 0.1 s of travel: the roll mode's collocation does not oscillate.
    const auto& plan = steps.back().plan;
    EXPECT_LE((plan.s[1] - plan.s[0]) / c.speed, options_.planner.max_step_time + 1e-9);
  }
}

}  // namespace
}  // namespace aras::cw
