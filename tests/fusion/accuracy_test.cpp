// The estimator against the ride simulator's truth, on every shipped scenario (all rider
// models), with the default sensor noise: the accuracy the planner's initial state needs, and
// which roll aiding works best.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "aras/road/geometry.hpp"
#include "ride_harness.hpp"

namespace aras::fusion {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr double kSettle = 3.0;  // from the start: the first course has oriented the estimate [s]

using test::scenario;
using test::shipped_options;

struct Accuracy {
  test::ErrorStatistics roll, roll_rate, yaw_rate, speed, accel, position, heading;
};

Accuracy measure(const ridesim::Scenario& s, const FusionOptions& options) {
  Accuracy a;
  test::ride(s, options, [&](const ridesim::Truth& t, const Estimator& estimator) {
    const Estimate& e = estimator.estimate();
    if (t.time < kSettle) return;
    a.roll.add(e.roll - t.roll);
    a.roll_rate.add(e.roll_rate - t.roll_rate);
    a.yaw_rate.add(e.yaw_rate - t.yaw_rate);
    a.speed.add(e.speed - t.speed);
    a.accel.add(e.accel_x - t.accel_x);
    a.position.add(std::hypot(e.x - t.x, e.y - t.y));
    a.heading.add(road::wrap_angle(e.yaw - t.yaw));
  });
  return a;
}

// One line per ride, RMS/max of each quantity (the closing note's table).
void print(const std::string& name, const Accuracy& a) {
  std::printf(
      "%-34s roll %4.2f/%4.2f deg  roll rate %4.2f/%4.2f deg/s  yaw rate %.4f/%.4f rad/s  "
      "speed %.3f/%.3f m/s  a_x %.3f/%.3f m/s2  position %.2f/%.2f m  heading %.2f/%.2f deg\n",
      name.c_str(), a.roll.rms() / kDegree, a.roll.max / kDegree, a.roll_rate.rms() / kDegree,
      a.roll_rate.max / kDegree, a.yaw_rate.rms(), a.yaw_rate.max, a.speed.rms(), a.speed.max,
      a.accel.rms(), a.accel.max, a.position.rms(), a.position.max, a.heading.rms() / kDegree,
      a.heading.max / kDegree);
}

// The bounds on the planner's initial state.
void expect_within_the_planners_needs(const std::string& name, const Accuracy& a) {
  EXPECT_LE(a.roll.rms(), 1.0 * kDegree) << name;
  EXPECT_LE(a.roll.max, 3.0 * kDegree) << name;
  EXPECT_LE(a.roll_rate.rms(), 2.0 * kDegree) << name;
  EXPECT_LE(a.yaw_rate.rms(), 0.02) << name;
  EXPECT_LE(a.speed.rms(), 0.15) << name;
  EXPECT_LE(a.accel.rms(), 0.3) << name;
  EXPECT_LE(a.position.rms(), 1.0) << name;
  EXPECT_LE(a.heading.rms(), 1.0 * kDegree) << name;
}

TEST(Accuracy, EveryShippedRideWithinThePlannersNeeds) {
  const FusionOptions options = shipped_options();
  for (const char* name :
       {"fig7_constant_speed", "curves_constant_speed", "curves_comfortable", "curves_late_braker",
        "curves_reactive", "speed_limit_drop", "lead_vehicle_braking"}) {
    const Accuracy a = measure(scenario(name), options);
    print(name, a);
    expect_within_the_planners_needs(name, a);
  }
}

// Gyro and accelerometer biases, 1 % of frames lost, a 10 s GNSS outage and a fault of each kind
// (config/scenarios/curves_sensor_faults.yaml): the biases are estimated, the outage dead
// reckoned, and the planner's bounds still hold over the whole ride.
TEST(Accuracy, AHarderSensorDayStillWithinThePlannersNeeds) {
  const char* name = "curves_sensor_faults";
  const Accuracy a = measure(scenario(name), shipped_options());
  print(name, a);
  expect_within_the_planners_needs(name, a);
}

TEST(Accuracy, RollAidingsCompared) {
  FusionOptions options = shipped_options();
  for (const auto& [aiding, label] : {std::pair{RollAiding::kAccelerometer, "accelerometer"},
                                      {RollAiding::kKinematicLean, "kinematic lean"},
                                      {RollAiding::kBoth, "both"}}) {
    options.roll_aiding = aiding;
    for (const char* name : {"curves_late_braker", "fig7_constant_speed"})
      print(std::string(label) + " " + name, measure(scenario(name), options));
  }
}

}  // namespace
}  // namespace aras::fusion
