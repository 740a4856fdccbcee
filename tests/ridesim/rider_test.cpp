// The rider models on a curve: the constant-speed rider holds its speed and its lane, the
// comfortable one stays inside its g-g envelope, the late braker brakes later and harder, and the
// reactive one reacts to the HMI's CAN frame after its reaction time, not before, and only when
// its HMI is on.
#include <gtest/gtest.h>

#include <cmath>

#include "aras/gateway/message_encoder.hpp"
#include "aras/ridesim/simulation.hpp"
#include "shipped_config.hpp"
#include "test_road.hpp"

namespace aras::ridesim {
namespace {

using gateway::CanFrame;
using gateway::testing_support::vehicle_dbc;

// Half the lane (3.5 m) less half a motorcycle's width: inside, the motorcycle is in its lane [m].
constexpr double kInLane = 1.75 - 0.4;

struct Extremes {
  double min_speed = 1e9, max_speed = 0.0, max_offset = 0.0;
  double max_lateral = 0.0, max_braking = 0.0, max_envelope = 0.0;
  double brake_onset = -1.0;  // distance where the rider first braked [m]
};

Extremes ride(const Scenario& scenario, double settle = 1.0) {
  Simulation sim(scenario, vehicle_dbc());
  std::vector<CanFrame> frames;
  Extremes e;
  const RiderOptions& r = scenario.rider;
  for (int i = 1; !sim.ended(); ++i) {
    sim.advance_to(i * 0.01, frames);
    frames.clear();
    const Truth& t = sim.truth();
    if (t.time < settle) continue;
    e.min_speed = std::min(e.min_speed, t.speed);
    e.max_speed = std::max(e.max_speed, t.speed);
    e.max_offset = std::max(e.max_offset, std::abs(t.n));
    const double lateral = std::abs(t.speed * t.yaw_rate);
    e.max_lateral = std::max(e.max_lateral, lateral);
    e.max_braking = std::max(e.max_braking, -t.accel_x);
    const double braking = std::max(0.0, -t.accel_x) / r.braking;
    e.max_envelope = std::max(e.max_envelope, std::hypot(braking, lateral / r.lateral_accel));
    if (e.brake_onset < 0.0 && t.front_brake_pressure > 1e4) e.brake_onset = t.distance;
  }
  EXPECT_NE(sim.summary().ended.find("distance reached"), std::string::npos) << sim.summary().ended;
  return e;
}

TEST(Rider, ConstantSpeedHoldsItsSpeedAndItsLaneThroughACurve) {
  const std::string road = test::write_straight_arc_road("constant", 150.0, 1.0 / 100.0, 300.0);
  const Extremes e = ride(test::scenario_on(road, 20.0, 500.0));  // 4 m/s^2 in the curve
  EXPECT_GT(e.min_speed, 19.5);
  EXPECT_LT(e.max_speed, 20.5);
  EXPECT_LT(e.max_offset, kInLane);
  EXPECT_LT(e.brake_onset, 0.0) << "it never slows for the curve";
  EXPECT_GT(e.max_lateral, 3.8);
}

Scenario profiled(const std::string& road, RiderModel model) {
  Scenario s = test::scenario_on(road, 25.0, 520.0);
  s.rider.model = model;
  if (model == RiderModel::kLateBraker) {
    s.rider.lateral_accel = 6.5;
    s.rider.braking = 6.5;
  } else {
    s.rider.lateral_accel = 3.5;
    s.rider.braking = 2.0;
  }
  return s;
}

TEST(Rider, ComfortableSlowsEarlyInsideItsEnvelopeAndTheLateBrakerLateAndHard) {
  const std::string road = test::write_straight_arc_road("profiled", 350.0, 1.0 / 50.0, 120.0);
  const Extremes comfortable = ride(profiled(road, RiderModel::kComfortable));
  EXPECT_LT(comfortable.max_lateral, 3.5 * 1.1);
  EXPECT_LT(comfortable.max_braking, 2.0 * 1.15);
  EXPECT_LT(comfortable.max_envelope, 1.15) << "braking and cornering combined";
  EXPECT_NEAR(comfortable.min_speed, std::sqrt(3.5 * 50.0), 1.0);
  EXPECT_LT(comfortable.max_offset, kInLane);

  const Extremes late = ride(profiled(road, RiderModel::kLateBraker));
  EXPECT_GT(late.brake_onset, comfortable.brake_onset + 50.0) << "brakes later";
  EXPECT_GT(late.max_braking, 2.0 * comfortable.max_braking) << "and harder";
  EXPECT_GT(late.min_speed, comfortable.min_speed + 2.0) << "and corners faster";
  EXPECT_LT(late.max_offset, kInLane);
}

// The HMI's command frame as the HMI manager sends it through the gateway.
CanFrame hmi_command(gateway::MessageEncoder& encoder, int icon) {
  CanFrame frame;
  std::string error;
  EXPECT_TRUE(encoder.encode(
      "HMI_Command", {{"HMI_Icon", icon}, {"HMI_IconColour", 1}, {"HMI_GloveVibration", 50}}, frame,
      error))
      << error;
  return frame;
}

struct Reaction {
  double throttle_closed = -1.0;  // first time the throttle was shut [s]
  double braking = -1.0;          // first time the front brake had pressure [s]
  double speed_after = 0.0;       // 3 s after the warning cleared [m/s]
  double speed_at_clear = 0.0;    // [m/s]
};

// A straight ride at 25 m/s; the HMI shows a curve warning from 3 s to 6 s (10 Hz frames).
Reaction react(bool hmi, bool corrupt = false) {
  const std::string road = test::write_straight_arc_road("reactive", 800.0, 0.0, 10.0);
  Scenario s = test::scenario_on(road, 25.0, 780.0);
  s.rider.model = RiderModel::kReactive;
  s.rider.hmi = hmi;
  Simulation sim(s, vehicle_dbc());
  gateway::MessageEncoder encoder(vehicle_dbc());
  std::vector<CanFrame> frames;
  Reaction r;
  for (int i = 1; i <= 1000 && !sim.ended(); ++i) {
    const double time = i * 0.01;
    if (i % 10 == 0 && time > 2.95 && time < 9.05) {
      CanFrame frame = hmi_command(encoder, time < 5.95 ? 1 : 0);
      if (corrupt) frame.data[7] ^= 0xFF;
      sim.receive(frame);
    }
    sim.advance_to(time, frames);
    frames.clear();
    const Truth& t = sim.truth();
    if (r.throttle_closed < 0.0 && t.throttle == 0.0) r.throttle_closed = t.time;
    if (r.braking < 0.0 && t.front_brake_pressure > 1e4) r.braking = t.time;
    if (std::abs(t.time - 6.0) < 1e-6) r.speed_at_clear = t.speed;
    if (std::abs(t.time - 9.0) < 1e-6) r.speed_after = t.speed;
  }
  return r;
}

TEST(Rider, ReactiveClosesTheThrottleAndBrakesOneReactionTimeAfterTheWarning) {
  const Reaction r = react(true);
  // The frame at 3.0 s reaches the rider's next control step; the hands act 1 s later.
  EXPECT_GE(r.throttle_closed, 4.0 - 1e-9);
  EXPECT_LE(r.throttle_closed, 4.02);
  EXPECT_GE(r.braking, 4.0 - 1e-9);
  EXPECT_LE(r.braking, 4.1);
  EXPECT_LT(r.speed_at_clear, 25.0 - 3.0 * 1.5) << "braked at about 3 m/s^2 for 2 s";
  EXPECT_NEAR(r.speed_after, r.speed_at_clear, 0.5) << "then holds what it slowed to";
}

TEST(Rider, ReactiveWithItsHmiOffOrACorruptFrameRidesOn) {
  for (const bool corrupt : {false, true}) {
    const Reaction r = react(/*hmi=*/corrupt, corrupt);
    EXPECT_LT(r.braking, 0.0) << (corrupt ? "a frame failing its CRC shows nothing" : "HMI off");
    EXPECT_NEAR(r.speed_after, 25.0, 0.5);
  }
}

}  // namespace
}  // namespace aras::ridesim
