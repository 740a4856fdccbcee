// The speed alert's core driven step by step at 10 Hz: the two rules (over the current limit,
// a lower limit ahead too close to slow for comfortably), "no limit" against "not known", stale
// and malformed inputs, the tolerance on the fused speed, the hysteresis, and the shipped config.
#include "aras/speed_alert/speed_alert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aras::speed_alert {
namespace {

using runtime::HealthState;
using L = WarningLevel;

constexpr double kKmh = 1.0 / 3.6;  // [m/s]
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
constexpr double kNotKnown = 0.0;
constexpr double kPeriod = 0.1;  // [s]

runtime::InputStatus fresh(const std::string& topic) {
  runtime::InputStatus status;
  status.topic = topic;
  status.received = true;
  status.stale = false;
  return status;
}

// A rider at `speed` on a road ahead of 400 m sampled every metre: `limit` up to `change_at`
// metres, `lower` from there on; state and road matched at the same instant.
Inputs ride(double speed, double limit, double lower = 0.0, int change_at = 401) {
  Inputs in;
  in.state.status = fresh("aras/state/vehicle");
  in.state.valid = true;
  in.state.stamp_ns = 1'000'000'000;
  in.state.speed = speed;
  in.road.status = fresh("aras/road/ahead");
  in.road.valid = true;
  in.road.stamp_ns = in.state.stamp_ns;
  in.road.spacing = 1.0;
  for (int i = 0; i <= 400; ++i) in.road.speed_limit.push_back(i < change_at ? limit : lower);
  return in;
}

// Steps `alert` from `t` for `seconds` on the same inputs; returns the last output.
StepOutput run_for(SpeedAlert& alert, double& t, double seconds, const Inputs& in) {
  StepOutput out;
  for (const double end = t + seconds; t < end - 1e-9; t += kPeriod) out = alert.step(t, in);
  return out;
}

// The distance the rule asks for: the reaction margin at the current speed, then the comfortable
// deceleration down to limit + tolerance.
double distance_to_slow(const SpeedAlertOptions& o, double speed, double limit) {
  const double w = limit + o.tolerance;
  return speed * o.reaction_time + (speed * speed - w * w) / (2.0 * o.comfortable_decel);
}

TEST(SpeedAlert, OverTheCurrentLimitIsImminentAfterOneStepOfCautionary) {
  SpeedAlert alert{SpeedAlertOptions{}};
  const Inputs in = ride(110 * kKmh, 100 * kKmh);
  EXPECT_EQ(alert.step(0.0, in).decision.level, L::kCautionary) << "one level up per step";
  const StepOutput out = alert.step(0.1, in);
  EXPECT_EQ(out.decision.level, L::kImminent);
  EXPECT_EQ(out.decision.distance_to_event, 0.0);
  EXPECT_EQ(out.decision.time_to_event, 0.0);
  EXPECT_EQ(out.decision.recommended_accel, -1.5);
  EXPECT_EQ(out.decision.reason, "30.6 m/s (110 km/h) where the limit is 27.8 m/s (100 km/h)");
  // 5 km/h beyond limit + tolerance, of the 20 km/h that make 100 %.
  EXPECT_NEAR(out.decision.risk_index, 25.0, 1e-9);
  EXPECT_EQ(out.health.state, HealthState::kOk);
}

TEST(SpeedAlert, TheToleranceIsOnTheFusedSpeed) {
  const SpeedAlertOptions o;
  SpeedAlert alert{o};
  double t = 0.0;
  // A speedometer over-reading by 10 % + 4 km/h shows 64.4 km/h here: the rider is not warned.
  const StepOutput within = run_for(alert, t, 5.0, ride(54.9 * kKmh, 50 * kKmh));
  EXPECT_EQ(within.decision.level, L::kNone);
  EXPECT_EQ(within.decision.recommended_accel, 0.0);
  EXPECT_EQ(within.decision.reason, "");
  EXPECT_EQ(within.decision.distance_to_event, -1.0) << "no lower limit ahead";
  EXPECT_EQ(run_for(alert, t, 0.2, ride(55.1 * kKmh, 50 * kKmh)).decision.level, L::kImminent);
}

TEST(SpeedAlert, DoesNotChatterAtLimitPlusTolerance) {
  const SpeedAlertOptions o;
  SpeedAlert alert{o};
  const double threshold = 50 * kKmh + o.tolerance;
  double t = 0.0;
  run_for(alert, t, 0.2, ride(threshold, 50 * kKmh));
  // Noise of +-1 km/h on the fused speed, inside the 2 km/h hysteresis: IMMINENT throughout.
  for (int i = 0; i < 100; ++i, t += kPeriod) {
    const double noise = (i % 2 == 0 ? -1.0 : 1.0) * kKmh;
    EXPECT_EQ(alert.step(t, ride(threshold + noise, 50 * kKmh)).decision.level, L::kImminent)
        << "step " << i;
  }
  // Just below the band it clears (the hold time is long over).
  const Inputs slower = ride(threshold - o.hysteresis - 0.1 * kKmh, 50 * kKmh);
  EXPECT_EQ(alert.step(t, slower).decision.level, L::kNone);
}

TEST(SpeedAlert, ARaisedLevelIsHeldForTheHoldTime) {
  const SpeedAlertOptions o;
  SpeedAlert alert{o};
  double t = 0.0;
  run_for(alert, t, 0.2, ride(60 * kKmh, 50 * kKmh));  // IMMINENT since t = 0.1
  const StepOutput held = run_for(alert, t, 0.8, ride(40 * kKmh, 50 * kKmh));
  EXPECT_EQ(held.decision.level, L::kImminent);
  EXPECT_EQ(held.decision.reason, "16.7 m/s (60 km/h) where the limit is 13.9 m/s (50 km/h)")
      << "what raised it";
  EXPECT_EQ(run_for(alert, t, 0.3, ride(40 * kKmh, 50 * kKmh)).decision.level, L::kNone);
}

TEST(SpeedAlert, ALowerLimitTooCloseToSlowForComfortablyIsCautionary) {
  const SpeedAlertOptions o;
  const double speed = 100 * kKmh;
  const double needed = distance_to_slow(o, speed, 50 * kKmh);
  ASSERT_NEAR(needed, 207.2, 0.1);

  SpeedAlert close{o};
  const int too_close = static_cast<int>(std::floor(needed));
  const StepOutput warned = close.step(0.0, ride(speed, 100 * kKmh, 50 * kKmh, too_close));
  EXPECT_EQ(warned.decision.level, L::kCautionary);
  EXPECT_EQ(warned.decision.distance_to_event, too_close);
  EXPECT_NEAR(warned.decision.time_to_event, too_close / speed, 1e-9);
  EXPECT_EQ(warned.decision.recommended_accel, -o.comfortable_decel);
  EXPECT_EQ(warned.decision.reason,
            "13.9 m/s (50 km/h) limit in 207 m: slowing from 27.8 m/s (100 km/h) comfortably "
            "needs 207 m");
  EXPECT_GT(warned.decision.risk_index, 0.0);

  SpeedAlert far{o};
  const int far_enough = too_close + 1;
  const StepOutput quiet = far.step(0.0, ride(speed, 100 * kKmh, 50 * kKmh, far_enough));
  EXPECT_EQ(quiet.decision.level, L::kNone);
  EXPECT_EQ(quiet.decision.distance_to_event, far_enough) << "the lower limit, told anyway";
  EXPECT_EQ(quiet.decision.risk_index, 0.0);

  // Slower riders need less: 60 km/h needs 34 m.
  SpeedAlert slow{o};
  EXPECT_EQ(slow.step(0.0, ride(60 * kKmh, 100 * kKmh, 50 * kKmh, 40)).decision.level, L::kNone);
  // Beyond the look-ahead a lower limit is not looked at.
  SpeedAlertOptions short_sight = o;
  short_sight.look_ahead = 100.0;
  SpeedAlert myopic{short_sight};
  const StepOutput unseen = myopic.step(0.0, ride(speed, 100 * kKmh, 50 * kKmh, 150));
  EXPECT_EQ(unseen.decision.level, L::kNone);
  EXPECT_EQ(unseen.decision.distance_to_event, -1.0);
}

TEST(SpeedAlert, NoLimitIsNoneAndALimitAfterItStillWarns) {
  SpeedAlert alert{SpeedAlertOptions{}};
  double t = 0.0;
  const StepOutput free = run_for(alert, t, 2.0, ride(250 * kKmh, kNoLimit));
  EXPECT_EQ(free.decision.level, L::kNone);
  EXPECT_EQ(free.decision.risk_index, 0.0);
  EXPECT_EQ(free.health.state, HealthState::kOk);
  // The end of an unlimited motorway stretch 100 m ahead, at 200 km/h.
  const StepOutput end = alert.step(t, ride(200 * kKmh, kNoLimit, 120 * kKmh, 100));
  EXPECT_EQ(end.decision.level, L::kCautionary);
  EXPECT_EQ(end.decision.distance_to_event, 100.0);
}

TEST(SpeedAlert, NotKnownIsUnavailableWithTheReason) {
  SpeedAlert alert{SpeedAlertOptions{}};
  const StepOutput out = alert.step(0.0, ride(30.0, kNotKnown));
  EXPECT_EQ(out.decision.level, L::kUnavailable);
  EXPECT_EQ(out.decision.reason, "aras/road/ahead: no speed limit known here");
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  EXPECT_EQ(out.health.reason, out.decision.reason);
  // A known limit here with an unknown stretch ahead can still be judged.
  EXPECT_EQ(alert.step(0.1, ride(20.0, 100 * kKmh, kNotKnown, 50)).decision.level, L::kNone);
}

TEST(SpeedAlert, StaleOrInvalidInputsAreUnavailableNamingTheTopic) {
  SpeedAlert alert{SpeedAlertOptions{}};
  double t = 0.0;
  const Inputs over = ride(120 * kKmh, 100 * kKmh);
  ASSERT_EQ(run_for(alert, t, 0.2, over).decision.level, L::kImminent);

  Inputs in = over;
  in.state.status.stale = true;
  in.state.status.reason = "deadline missed";
  StepOutput out = alert.step(t, in);
  EXPECT_EQ(out.decision.level, L::kUnavailable) << "at once, never NONE";
  EXPECT_EQ(out.decision.reason, "aras/state/vehicle: deadline missed");
  EXPECT_EQ(out.health.state, HealthState::kDegraded);
  EXPECT_EQ(out.decision.risk_index, 0.0);
  EXPECT_EQ(out.decision.distance_to_event, -1.0);

  in = over;
  in.road.status.received = false;
  in.road.status.reason = "awaiting first sample";
  EXPECT_EQ(alert.step(t, in).decision.reason, "aras/road/ahead: awaiting first sample");
  in = over;
  in.state.valid = false;
  EXPECT_EQ(alert.step(t, in).decision.reason,
            "aras/state/vehicle: fusion reports an invalid state");
  in = over;
  in.road.valid = false;
  EXPECT_EQ(alert.step(t, in).decision.reason,
            "aras/road/ahead: invalid (off the map or no vehicle state)");
  // Back to fresh inputs: judged again from NONE, one level per step.
  EXPECT_EQ(alert.step(t + 0.1, over).decision.level, L::kCautionary);
}

TEST(SpeedAlert, MalformedRoadSamplesAreDroppedAndUnavailable) {
  SpeedAlert alert{SpeedAlertOptions{}};
  for (const auto& spoil : std::vector<void (*)(Inputs&)>{
           [](Inputs& in) { in.road.speed_limit[10] = std::nan(""); },
           [](Inputs& in) { in.road.speed_limit[0] = -1.0; },
           [](Inputs& in) { in.road.speed_limit.clear(); },
           [](Inputs& in) { in.road.spacing = 0.0; },
       }) {
    Inputs in = ride(20.0, 100 * kKmh);
    spoil(in);
    const StepOutput out = alert.step(0.0, in);
    EXPECT_TRUE(out.dropped);
    EXPECT_EQ(out.decision.level, L::kUnavailable);
    EXPECT_EQ(out.decision.reason, "aras/road/ahead: malformed speed limits or sample spacing");
  }
}

// The road ahead is matched from an older state: the vehicle is further on by speed x age.
TEST(SpeedAlert, TheRoadAheadIsMovedToWhereTheVehicleIsNow) {
  SpeedAlert alert{SpeedAlertOptions{}};
  Inputs in = ride(20.0, 100 * kKmh, 50 * kKmh, 2);  // 72 km/h, a 50 km/h limit from 2 m
  EXPECT_EQ(alert.step(0.0, in).decision.distance_to_event, 2.0);
  in.road.stamp_ns -= 150'000'000;  // 3 m ago: the vehicle is inside the 50 km/h zone
  alert.step(0.1, in);
  const StepOutput out = alert.step(0.2, in);
  EXPECT_EQ(out.decision.level, L::kImminent);
  EXPECT_EQ(out.decision.reason, "20.0 m/s (72 km/h) where the limit is 13.9 m/s (50 km/h)");
}

TEST(SpeedAlertOptions, TheShippedFileLoadsAsTheDefaults) {
  const runtime::ConfigNode config = runtime::ConfigNode::load_file(
      std::string(ARAS_SPEED_ALERT_CONFIG_DIR) + "/speed_alert.yaml");
  const SpeedAlertOptions o = load_speed_alert_options(config);
  config.skip("node");
  config.finish();
  const SpeedAlertOptions d;
  EXPECT_EQ(o.rate, d.rate);
  EXPECT_NEAR(o.tolerance, d.tolerance, 1e-3);
  EXPECT_NEAR(o.hysteresis, d.hysteresis, 1e-3);
  EXPECT_EQ(o.hold_time, d.hold_time);
  EXPECT_EQ(o.comfortable_decel, d.comfortable_decel);
  EXPECT_EQ(o.reaction_time, d.reaction_time);
  EXPECT_EQ(o.look_ahead, d.look_ahead);
  EXPECT_NEAR(o.full_risk_overspeed, d.full_risk_overspeed, 1e-3);
}

std::string error_of(const std::string& yaml) {
  try {
    const auto config = runtime::ConfigNode::from_string(yaml, "sa.yaml");
    load_speed_alert_options(config);
    config.finish();
  } catch (const runtime::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SpeedAlertOptions, BadValuesAreOneLineNamingFileAndKey) {
  const std::string good =
      "rate: 10\ntolerance: 1.389\nhysteresis: 0.556\nhold_time: 1\ncomfortable_decel: 1.5\n"
      "reaction_time: 1\nlook_ahead: 400\nfull_risk_overspeed: 5.556\n";
  EXPECT_EQ(error_of(good), "");
  EXPECT_EQ(error_of(good + "tolerence: 2\n"), "sa.yaml: tolerence: unknown key");
  EXPECT_EQ(error_of("rate: 10\n"), "sa.yaml: tolerance: missing value");
  const std::string zero_tolerance = error_of(
      "rate: 10\ntolerance: 0\nhysteresis: 0.556\nhold_time: 1\ncomfortable_decel: 1.5\n"
      "reaction_time: 1\nlook_ahead: 400\nfull_risk_overspeed: 5.556\n");
  EXPECT_EQ(zero_tolerance.rfind("sa.yaml: tolerance: 0 is out of range", 0), 0u) << zero_tolerance;
}

}  // namespace
}  // namespace aras::speed_alert
