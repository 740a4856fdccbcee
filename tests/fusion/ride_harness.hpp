// A ride through the simulator's sensors into the estimator, as on the vehicle but in one process
// and deterministic: the simulator core emits its CAN frames, the gateway core (the shipped DBC
// and mapping) checks and assembles them into topic samples, and those become the estimator's
// samples as the fusion node converts them. At every IMU sample the estimate is compared with the
// simulator's truth of that instant.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "aras/fusion/estimator.hpp"
#include "aras/gateway/gateway.hpp"
#include "aras/ridesim/simulation.hpp"
#include "shipped_config.hpp"

namespace aras::fusion::test {

struct Pair {
  ridesim::Truth truth;
  Estimate estimate;
};

inline double field(const gateway::TopicSample& s, const char* name) {
  const auto& fields = s.mapping->fields;
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].field.info->name == name) return s.values[i];
  return NAN;
}

inline bool valid(const gateway::TopicSample& s, const char* name) {
  const auto& rules = s.mapping->validity;
  for (std::size_t i = 0; i < rules.size(); ++i)
    if (rules[i].field.info->name == name) return s.validity[i];
  return false;
}

// Rides `scenario` to its end (or `until` seconds), calling `on_imu` after each IMU sample with
// the truth and the estimate of that instant. `tamper` may change a GNSS sample (a jump);
// `silent` [s] drops every frame while it says so (the gateway gone).
inline void ride(const ridesim::Scenario& scenario, const FusionOptions& options,
                 const std::function<void(const ridesim::Truth&, const Estimator&)>& on_imu,
                 double until = 1e9, const std::function<void(GnssSample&)>& tamper = nullptr,
                 const std::function<bool(double)>& silent = nullptr) {
  const gateway::Dbc& dbc = gateway::testing_support::vehicle_dbc();
  ridesim::Simulation sim(scenario, dbc);
  const road::GeoProjection projection(sim.map().header);
  Estimator estimator(options, &projection);
  struct NullBus final : gateway::CanBus {
    bool receive(gateway::CanFrame&, int) override { return false; }
    bool send(const gateway::CanFrame&) override { return true; }
  } bus;
  gateway::Gateway gw(dbc, gateway::testing_support::shipped_mapping(), bus, nullptr);
  std::vector<gateway::CanFrame> frames;
  std::vector<gateway::TopicSample> samples;
  for (int step = 1; !sim.ended() && step * 0.002 <= until + 1e-9; ++step) {
    frames.clear();
    sim.advance_to(step * 0.002, frames);
    if (silent && silent(step * 0.002)) continue;
    for (const gateway::CanFrame& frame : frames) {
      gw.on_frame(frame, frame.timestamp);
      gw.take_samples(samples);
      for (const gateway::TopicSample& s : samples) {
        const std::string topic(s.mapping->topic->name);
        if (topic == "aras/sensor/imu") {
          ImuSample imu;
          imu.time = s.timestamp;
          imu.rate[0] = field(s, "roll_rate");
          imu.rate[1] = field(s, "pitch_rate");
          imu.rate[2] = field(s, "yaw_rate");
          imu.accel[0] = field(s, "accel_x");
          imu.accel[1] = field(s, "accel_y");
          imu.accel[2] = field(s, "accel_z");
          imu.rates_valid = valid(s, "rates_valid");
          imu.accel_valid = valid(s, "accel_valid");
          estimator.imu(imu);
          on_imu(sim.truth(), estimator);
        } else if (topic == "aras/sensor/vehicle") {
          WheelSample wheels;
          wheels.time = s.timestamp;
          wheels.front = field(s, "front_wheel_speed");
          wheels.rear = field(s, "rear_wheel_speed");
          wheels.valid = valid(s, "wheel_speeds_valid");
          wheels.abs_active = field(s, "abs_active") != 0.0;
          wheels.front_brake_pressure = field(s, "front_brake_pressure");
          wheels.rear_brake_pressure = field(s, "rear_brake_pressure");
          estimator.wheels(wheels);
        } else if (topic == "aras/sensor/gnss") {
          GnssSample gnss;
          gnss.time = s.timestamp;
          gnss.latitude_deg = field(s, "latitude_deg");
          gnss.longitude_deg = field(s, "longitude_deg");
          gnss.speed = field(s, "speed");
          gnss.course = field(s, "course");
          gnss.horizontal_accuracy = field(s, "horizontal_accuracy");
          gnss.valid = valid(s, "valid");
          if (tamper) tamper(gnss);
          estimator.gnss(gnss);
        }
      }
    }
  }
}

// The shipped fusion options and a shipped scenario, as the node and aras-ridesim load them.
inline FusionOptions shipped_options() {
  return load_fusion_options(runtime::ConfigNode::load_file(ARAS_FUSION_CONFIG));
}

inline ridesim::Scenario scenario(const std::string& name) {
  return ridesim::load_scenario(std::string(ARAS_SCENARIOS_DIR) + "/" + name + ".yaml",
                                gateway::testing_support::vehicle_dbc(),
                                ARAS_RIDESIM_CONFIG_DIR "/plant.yaml");
}

// RMS and max of one error.
struct ErrorStatistics {
  double sum_squares = 0.0, max = 0.0;
  std::size_t count = 0;
  void add(double e) {
    sum_squares += e * e;
    max = std::max(max, std::abs(e));
    ++count;
  }
  double rms() const {
    return count > 0 ? std::sqrt(sum_squares / static_cast<double>(count)) : 0.0;
  }
};

}  // namespace aras::fusion::test
