// The frontal collision warning's core: the required deceleration against a simulation of the
// two vehicles, the lane ahead on a curve, the target's braking estimate, and the levels.
#include "aras/fcw/collision_warning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace aras::fcw {
namespace {

// The closest the rider comes to the target braking at `decel` after `reaction` [m].
double closest_gap(double range, double v, double vt, double at, double reaction, double decel) {
  double gap = range, dt = 1e-3;
  for (double t = 0.0; t < 60.0 && (v > 0.0 || vt > 0.0); t += dt) {
    if (t >= reaction) v = std::max(0.0, v - decel * dt);
    vt = std::max(0.0, vt + at * dt);
    gap += (vt - v) * dt;
    if (gap < 0.0) return gap;
    if (v == 0.0) break;
  }
  return gap;
}

TEST(RequiredDeceleration, TextbookCases) {
  // 30 m behind a car 10 m/s slower: 20 m left after 1 s, 10 m/s to lose in them.
  EXPECT_NEAR(required_deceleration(30.0, 20.0, 10.0, 0.0, 1.0), 2.5, 1e-9);
  // A stationary target 50 m ahead at 20 m/s: 30 m after the reaction.
  EXPECT_NEAR(required_deceleration(50.0, 20.0, 0.0, 0.0, 1.0), 400.0 / 60.0, 1e-9);
  // Reached during the reaction.
  EXPECT_TRUE(std::isinf(required_deceleration(10.0, 20.0, 0.0, 0.0, 1.0)));
  // Pulling away: nothing needed.
  EXPECT_EQ(required_deceleration(30.0, 20.0, 25.0, 0.0, 1.0), 0.0);
}

TEST(RequiredDeceleration, IsJustEnoughAgainstASimulationOfBothVehicles) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> range(15.0, 120.0), speed(5.0, 35.0), accel(-8.0, 0.0),
      reaction(0.0, 1.5);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double r = range(random), v = speed(random), vt = speed(random) * 0.8;
    const double at = accel(random), tr = reaction(random);
    const double d = required_deceleration(r, v, vt, at, tr);
    if (!std::isfinite(d) || d < 0.5 || d > 15.0) continue;
    EXPECT_GE(closest_gap(r, v, vt, at, tr, d * 1.01), -0.05)
        << "r " << r << " v " << v << " vt " << vt << " at " << at << " tr " << tr;
    EXPECT_LT(closest_gap(r, v, vt, at, tr, d * 0.95), 0.0)
        << "r " << r << " v " << v << " vt " << vt << " at " << at << " tr " << tr;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

runtime::InputStatus fresh() {
  runtime::InputStatus s;
  s.received = true;
  s.stale = false;
  return s;
}

RoadInput arc_road(double kappa, double half_width = 1.75) {
  RoadInput road;
  road.status = fresh();
  road.valid = true;
  road.spacing = 2.0;
  road.kappa.assign(200, kappa);
  road.b_left.assign(200, half_width);
  road.b_right.assign(200, -half_width);
  return road;
}

TEST(LanePosition, StraightAndCurvedLanes) {
  const RoadInput straight = arc_road(0.0);
  EXPECT_TRUE(lane_position(straight, 0.0, 50.0, 0.5, 0.3, 3.5).inside);
  EXPECT_FALSE(lane_position(straight, 0.0, 50.0, 3.5, 0.3, 3.5).inside) << "the next lane";
  // A right-hand curve of 100 m radius: 50 m on, the lane centre is ~12.8 m to the right.
  const RoadInput right = arc_road(-0.01);
  const double theta = 0.5, cx = 100.0 * std::sin(theta), cy = -100.0 * (1.0 - std::cos(theta));
  EXPECT_TRUE(lane_position(right, 0.0, cx, cy, 0.3, 3.5).inside);
  const LanePosition next =
      // The lane's left normal there: it heads -theta.
      lane_position(right, 0.0, cx + 3.5 * std::sin(theta), cy + 3.5 * std::cos(theta), 0.3, 3.5);
  EXPECT_FALSE(next.inside) << "a car in the next lane of the curve";
  EXPECT_NEAR(next.offset, 3.5, 0.2);
  EXPECT_FALSE(lane_position(right, 0.0, 50.0, 0.0, 0.3, 3.5).inside)
      << "straight ahead of the radar is off the lane in a curve";
  // The vehicle 1 m left of its lane centre: a target on the centre is 1 m to its right.
  RoadInput offset = arc_road(0.0);
  offset.n = 1.0;
  EXPECT_NEAR(lane_position(offset, 0.0, 40.0, -1.0, 0.3, 3.5).offset, 0.0, 1e-9);
  // No road: the yaw rate's circle, the fallback width.
  RoadInput none;
  EXPECT_TRUE(lane_position(none, -0.01, 40.0, -8.0, 0.3, 3.5).inside);
  EXPECT_FALSE(lane_position(none, 0.0, 40.0, -8.0, 0.3, 3.5).inside);
}

FcwOptions options() {
  FcwOptions o;  // the defaults are config/fcw/fcw.yaml's
  return o;
}

Inputs closing_in(double range, double range_rate, double time, double speed = 22.0) {
  Inputs in;
  in.radar.status = fresh();
  in.radar.sensor_ok = true;
  in.radar.target = true;
  in.radar.time = time;
  in.radar.range = range;
  in.radar.range_rate = range_rate;
  in.state.status = fresh();
  in.state.valid = true;
  in.state.speed = speed;
  in.road = arc_road(0.0);
  return in;
}

TEST(CollisionWarning, ALeadVehicleBrakingHardIsWarnedCautionaryThenImminent) {
  CollisionWarning fcw(options());
  // 60 m behind a car at the same 22 m/s that brakes at 6 m/s^2 from t = 1 s.
  double range = 60.0, lead = 22.0, first_cautionary = -1.0, first_imminent = -1.0;
  for (double t = 0.0; t < 5.0; t += 0.05) {
    if (t >= 1.0) lead = std::max(0.0, lead - 6.0 * 0.05);
    range += (lead - 22.0) * 0.05;
    const StepOutput out = fcw.step(t, closing_in(range, lead - 22.0, t));
    if (out.decision.level == WarningLevel::kCautionary && first_cautionary < 0)
      first_cautionary = t;
    if (out.decision.level == WarningLevel::kImminent && first_imminent < 0) {
      first_imminent = t;
      EXPECT_NEAR(out.assessment.target_accel, -6.0, 1.5) << "its braking seen";
      EXPECT_GT(out.decision.time_to_event, 0.0);
      EXPECT_LT(out.decision.recommended_accel, -5.0);
    }
  }
  EXPECT_GT(first_cautionary, 1.0);
  EXPECT_LT(first_cautionary, 2.0) << "within a second of the lead braking";
  EXPECT_GT(first_imminent, first_cautionary);
}

TEST(CollisionWarning, AStationaryTargetInTheNextLaneOfACurveIsNoHazard) {
  CollisionWarning fcw(options());
  const double theta = 0.3;                  // 30 m into a right curve of 100 m radius
  const double x = 103.5 * std::sin(theta);  // 3.5 m outside the lane centre's 100 m
  const double y = -100.0 + 103.5 * std::cos(theta);
  for (double t = 0.0; t < 2.0; t += 0.05) {
    Inputs in = closing_in(std::hypot(x, y), -22.0, t);
    in.radar.azimuth = std::atan2(y, x);
    in.road = arc_road(-0.01);
    const StepOutput out = fcw.step(t, in);
    EXPECT_EQ(out.decision.level, WarningLevel::kNone) << t;
    EXPECT_FALSE(out.assessment.in_lane);
  }
}

TEST(CollisionWarning, StaleOrFaultyInputsAreUnavailableWithTheReason) {
  CollisionWarning fcw(options());
  Inputs in = closing_in(80.0, 0.0, 0.0);
  in.radar.status.stale = true;
  in.radar.status.reason = "deadline missed";
  StepOutput out = fcw.step(0.0, in);
  EXPECT_EQ(out.decision.level, WarningLevel::kUnavailable);
  EXPECT_EQ(out.decision.reason, "aras/sensor/radar: deadline missed");
  in = closing_in(80.0, 0.0, 0.1);
  in.radar.sensor_ok = false;
  EXPECT_EQ(fcw.step(0.1, in).decision.level, WarningLevel::kUnavailable);
  in = closing_in(80.0, 0.0, 0.2);
  in.state.valid = false;
  EXPECT_EQ(fcw.step(0.2, in).decision.level, WarningLevel::kUnavailable);
  in = closing_in(80.0, 0.0, 0.3);
  in.radar.target = false;
  EXPECT_EQ(fcw.step(0.3, in).decision.level, WarningLevel::kNone) << "no target, no hazard";
  in.road.status.stale = true;
  out = fcw.step(0.35, in);
  EXPECT_EQ(out.decision.level, WarningLevel::kNone) << "the yaw rate's lane instead";
  EXPECT_EQ(out.health.state, runtime::HealthState::kDegraded);
}

TEST(FcwOptions, TheShippedFileHoldsTheDefaultsAndBadValuesAreNamed) {
  const auto config = runtime::ConfigNode::load_file(ARAS_FCW_CONFIG);
  config.skip("node");
  const FcwOptions o = load_fcw_options(config);
  config.finish();
  const FcwOptions d;
  EXPECT_EQ(o.rate, d.rate);
  EXPECT_EQ(o.reaction_time, d.reaction_time);
  EXPECT_EQ(o.cautionary_decel, d.cautionary_decel);
  EXPECT_EQ(o.imminent_decel, d.imminent_decel);
  EXPECT_EQ(o.hysteresis, d.hysteresis);
  EXPECT_EQ(o.hold_time, d.hold_time);
  EXPECT_EQ(o.full_risk_decel, d.full_risk_decel);
  EXPECT_EQ(o.range_rate_noise, d.range_rate_noise);
  EXPECT_EQ(o.relative_jerk_noise, d.relative_jerk_noise);
  EXPECT_EQ(o.lane_margin, d.lane_margin);
  EXPECT_EQ(o.fallback_lane_width, d.fallback_lane_width);

  const auto load = [](const std::string& imminent) {
    const auto c = runtime::ConfigNode::from_string(
        "rate: 20\nreaction_time: 1\ncautionary_decel: 3\nimminent_decel: " + imminent +
            "\nhysteresis: 0.5\nhold_time: 1\nfull_risk_decel: 8\nrange_rate_noise: 0.1\n"
            "relative_jerk_noise: 10\nlane_margin: 0.3\nfallback_lane_width: 3.5\n",
        "fcw.yaml");
    return load_fcw_options(c);
  };
  EXPECT_NO_THROW(load("6.5"));
  EXPECT_THROW(load("7.0"), runtime::ConfigError) << "past 0.68 g";
  EXPECT_THROW(load("2.0"), runtime::ConfigError) << "below cautionary";
}

}  // namespace
}  // namespace aras::fcw
