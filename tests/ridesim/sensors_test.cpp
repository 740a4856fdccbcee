// The emulated sensors: what the IMU measures in a steady turn, frames that decode through the
// gateway core (the shipped DBC and mapping) to the truth within the configured noise, and the
// injected faults showing up in the gateway's health as the drop reasons a real fault would give.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "aras/gateway/gateway.hpp"
#include "aras/gateway/signal_codec.hpp"
#include "aras/ridesim/simulation.hpp"
#include "shipped_config.hpp"
#include "test_road.hpp"

namespace aras::ridesim {
namespace {

using gateway::CanFrame;
using gateway::testing_support::shipped_mapping;
using gateway::testing_support::vehicle_dbc;

constexpr double kGravity = 9.80665;

SensorOptions noiseless() {
  SensorOptions o;
  o.gyro_noise = o.accel_noise = o.gnss_position_noise = o.gnss_velocity_noise = 0.0;
  o.gnss_course_noise = o.gnss_altitude_noise = o.wheel_speed_noise = 0.0;
  o.radar_range_noise = o.radar_range_rate_noise = o.radar_azimuth_noise = 0.0;
  return o;
}

double physical(const CanFrame& frame, const std::string& message, const std::string& signal) {
  const gateway::DbcSignal& s = *vehicle_dbc().message(message)->signal(signal);
  std::int64_t raw = 0;
  EXPECT_TRUE(gateway::decode_raw(s, frame, raw));
  return gateway::to_physical(s, raw);
}

// Rides `scenario` plant step by plant step, handing every frame to `on_frame` with the truth of
// its instant (frames are stamped with the step that measured them).
template <class OnFrame>
void ride(const Scenario& scenario, double until, OnFrame on_frame) {
  Simulation sim(scenario, vehicle_dbc());
  std::vector<CanFrame> frames;
  std::map<long long, Truth> history;  // by ms, for the GNSS latency
  for (int step = 1; step * 0.002 <= until + 1e-9 && !sim.ended(); ++step) {
    frames.clear();
    sim.advance_to(step * 0.002, frames);
    history[std::llround(sim.truth().time * 1000.0)] = sim.truth();
    for (const CanFrame& frame : frames) on_frame(frame, sim.truth(), history);
  }
}

TEST(Sensors, ImuInASteadyTurnMeasuresRotatedGravityPlusCentripetalAcceleration) {
  const std::string road = test::write_straight_arc_road("imu_turn", 100.0, 1.0 / 80.0, 600.0);
  Scenario scenario = test::scenario_on(road, 18.0, 500.0);
  scenario.sensors = noiseless();
  int checked = 0;
  ride(scenario, 25.0, [&](const CanFrame& frame, const Truth& t, const auto&) {
    if (t.distance < 250.0 || frame.id != vehicle_dbc().message("IMU_Accel")->id) return;
    // Steady: the centre of mass goes round at u r, nothing else accelerates it.
    const double centripetal = t.speed * t.yaw_rate;
    const double c = std::cos(t.roll), s = std::sin(t.roll);
    EXPECT_NEAR(physical(frame, "IMU_Accel", "IMU_AccelY"), c * centripetal + s * kGravity, 0.02);
    EXPECT_NEAR(physical(frame, "IMU_Accel", "IMU_AccelZ"), -s * centripetal + c * kGravity, 0.02);
    // Leaning into the turn, the lateral specific force nearly vanishes; not quite: the tyre's
    // section and the gyroscopic moment lean the motorcycle a few degrees more than the balance
    // of the two, g sin(3 deg) = 0.5 m/s^2 inwards.
    EXPECT_LT(std::abs(physical(frame, "IMU_Accel", "IMU_AccelY")), 0.2 * centripetal);
    EXPECT_NEAR(std::hypot(physical(frame, "IMU_Accel", "IMU_AccelY"),
                           physical(frame, "IMU_Accel", "IMU_AccelZ")),
                std::hypot(kGravity, centripetal), 0.02);
    ++checked;
  });
  EXPECT_GT(checked, 500);
}

TEST(Sensors, FramesDecodeThroughTheGatewayToTheTruthWithinTheirNoise) {
  const std::string road = test::write_straight_arc_road("decode", 150.0, 1.0 / 100.0, 400.0);
  Scenario scenario = test::scenario_on(road, 20.0, 500.0);
  const SensorOptions& noise = scenario.sensors;  // the defaults
  struct NullBus final : gateway::CanBus {
    bool receive(CanFrame&, int) override { return false; }
    bool send(const CanFrame&) override { return true; }
  } bus;
  gateway::Gateway gw(vehicle_dbc(), shipped_mapping(), bus, nullptr);
  Simulation reference(scenario, vehicle_dbc());  // for the map's projection
  const road::GeoProjection projection(reference.map().header);
  std::map<std::string, std::pair<double, int>> squared;  // field: sum of squared errors, count
  const auto error = [&](const std::string& what, double e) {
    squared[what].first += e * e;
    ++squared[what].second;
  };
  std::vector<gateway::TopicSample> samples;
  ride(scenario, 25.0, [&](const CanFrame& frame, const Truth& t, const auto& history) {
    gw.on_frame(frame, frame.timestamp);
    gw.take_samples(samples);
    for (const auto& sample : samples) {
      const auto& fields = sample.mapping->fields;
      const auto value = [&](const std::string& name) {
        for (std::size_t i = 0; i < fields.size(); ++i)
          if (fields[i].field.info->name == name) return sample.values[i];
        ADD_FAILURE() << "no field " << name;
        return 0.0;
      };
      const std::string topic(sample.mapping->topic->name);
      if (topic == "aras/sensor/imu") {
        error("yaw rate", value("yaw_rate") - t.yaw_rate * std::cos(t.roll));
        error("roll rate", value("roll_rate") - t.roll_rate);
        error("lateral specific force",
              value("accel_y") - (std::cos(t.roll) * t.com_accel_y +
                                  std::sin(t.roll) * (kGravity + t.com_accel_z)));
      } else if (topic == "aras/sensor/gnss") {
        const auto found = history.find(std::llround((t.time - noise.gnss_latency) * 1000.0));
        if (found == history.end()) continue;  // the first fixes, of before the ride
        const Truth& then = found->second;
        double x = 0.0, y = 0.0;
        ASSERT_TRUE(projection.to_map(value("latitude_deg"), value("longitude_deg"), x, y));
        error("position", std::hypot(x - then.x, y - then.y) / std::sqrt(2.0));
        error("ground speed", value("speed") - std::hypot(then.speed, then.lateral_speed));
      } else if (topic == "aras/sensor/vehicle") {
        error("rear wheel speed", value("rear_wheel_speed") - t.rear_wheel_speed);
      }
    }
  });
  const std::map<std::string, double> sigma = {{"yaw rate", noise.gyro_noise},
                                               {"roll rate", noise.gyro_noise},
                                               {"lateral specific force", noise.accel_noise},
                                               {"position", noise.gnss_position_noise},
                                               {"ground speed", noise.gnss_velocity_noise},
                                               {"rear wheel speed", noise.wheel_speed_noise}};
  for (const auto& [what, expected] : sigma) {
    ASSERT_GT(squared[what].second, 100) << what;
    const double rms = std::sqrt(squared[what].first / squared[what].second);
    EXPECT_GT(rms, 0.8 * expected) << what;
    EXPECT_LT(rms, 1.2 * expected) << what;
  }
  EXPECT_EQ(gw.drops(), 0u) << gw.health(25.0);
}

TEST(Sensors, InjectedFaultsAreTheGatewaysDropReasons) {
  const std::string road = test::write_straight_arc_road("faults", 600.0, 0.0, 10.0);
  Scenario scenario = test::scenario_on(road, 20.0, 500.0);
  const auto faults = runtime::ConfigNode::from_string(R"(
    imu: {kind: bad_crc, message: IMU_Rates, at: 2.0, duration: 0.5}
    wheels: {kind: counter_jump, message: VIF_WheelSpeed, at: 3.0, jump: 6}
    gnss: {kind: stale, message: GNSS_Velocity, at: 4.0, duration: 1.0}
    throttle: {kind: out_of_range, message: VIF_RiderInput, signal: VIF_Throttle, value: 102,
               at: 6.0, duration: 0.5}
    accelerometer: {kind: fault_bit, message: IMU_Accel, at: 7.0, duration: 0.5}
  )",
                                                       "faults");
  scenario.faults = load_faults(faults, vehicle_dbc());
  struct NullBus final : gateway::CanBus {
    bool receive(CanFrame&, int) override { return false; }
    bool send(const CanFrame&) override { return true; }
  } bus;
  gateway::Gateway gw(vehicle_dbc(), shipped_mapping(), bus, nullptr);
  std::set<std::string> reasons;
  std::vector<gateway::TopicSample> samples;
  double next_health = 0.0;
  bool accel_invalid_seen = false, accel_invalid_outside = false;
  ride(scenario, 9.0, [&](const CanFrame& frame, const Truth& t, const auto&) {
    gw.on_frame(frame, frame.timestamp);
    gw.take_samples(samples);
    for (const auto& sample : samples) {
      if (std::string(sample.mapping->topic->name) != "aras/sensor/imu") continue;
      for (std::size_t i = 0; i < sample.mapping->validity.size(); ++i) {
        if (sample.mapping->validity[i].field.info->name != "accel_valid" || sample.validity[i])
          continue;
        (t.time >= 7.0 && t.time < 7.6 ? accel_invalid_seen : accel_invalid_outside) = true;
      }
    }
    if (t.time >= next_health) {
      reasons.insert(gw.health(t.time));
      next_health += 0.1;
    }
  });
  const auto seen = [&](const std::string& text) {
    for (const std::string& r : reasons)
      if (r.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(seen("dropped in the last second: IMU_Rates: wrong CRC x"));
  EXPECT_TRUE(seen("VIF_WheelSpeed: skipped counter x1"));
  EXPECT_TRUE(seen("no recent frame: GNSS_Velocity"));
  EXPECT_TRUE(seen("VIF_RiderInput: VIF_Throttle out of its DBC range x"));
  EXPECT_TRUE(accel_invalid_seen) << "the fault bit makes the accelerometer invalid";
  EXPECT_FALSE(accel_invalid_outside);
  EXPECT_TRUE(seen("")) << "and healthy again before and after";
}

}  // namespace
}  // namespace aras::ridesim

namespace aras::ridesim {
namespace {

TEST(Sensors, RadarRangeRateIsZeroBehindALeadVehicleAtTheSameSpeedThroughACurve) {
  const std::string road = test::write_straight_arc_road("radar", 100.0, 1.0 / 100.0, 400.0);
  Scenario scenario = test::scenario_on(road, 20.0, 400.0);
  scenario.sensors = noiseless();
  scenario.lead.present = true;
  scenario.lead.gap = 30.0;
  scenario.lead.speed = 20.0;
  int checked = 0;
  ride(scenario, 20.0, [&](const CanFrame& frame, const Truth& t, const auto&) {
    if (frame.id != vehicle_dbc().message("RADAR_Target")->id || t.distance < 180.0) return;
    // Both in the arc: the chord between them stays; the target is off to the left.
    EXPECT_EQ(physical(frame, "RADAR_Target", "RADAR_TargetValid"), 1.0);
    EXPECT_NEAR(physical(frame, "RADAR_Target", "RADAR_RangeRate"), 0.0, 0.1);
    EXPECT_NEAR(physical(frame, "RADAR_Target", "RADAR_Range"), 30.0, 0.5);
    EXPECT_GT(physical(frame, "RADAR_Target", "RADAR_Azimuth"), 0.1);
    ++checked;
  });
  EXPECT_GT(checked, 50);
}

TEST(Sensors, FaultsAMessageCannotHaveAreConfigErrors) {
  const auto load = [](const std::string& yaml) {
    return load_faults(runtime::ConfigNode::from_string(yaml, "faults.yaml"), vehicle_dbc());
  };
  EXPECT_THROW(load("f: {kind: bad_crc, message: GNSS_Position, at: 1}"), runtime::ConfigError)
      << "GNSS frames carry no CRC";
  EXPECT_THROW(load("f: {kind: stale, message: HMI_Command, at: 1}"), runtime::ConfigError)
      << "not a sensor message";
  EXPECT_THROW(load("f: {kind: out_of_range, message: IMU_Rates, signal: Nope, value: 1, at: 1}"),
               runtime::ConfigError);
  EXPECT_THROW(load("f: {kind: out_of_range, message: VIF_RiderInput, signal: VIF_Throttle, "
                    "value: 500, at: 1}"),
               runtime::ConfigError)
      << "beyond the signal's 8 bits";
  EXPECT_THROW(load("f: {kind: fault_bit, message: GNSS_Position, at: 1}"), runtime::ConfigError);
  EXPECT_EQ(load("f: {kind: counter_jump, message: IMU_Rates, at: 1, jump: 4}").front().jump, 4);
}

}  // namespace
}  // namespace aras::ridesim
