// aras-fusion: scenario reconstruction on the bus. The estimator (aras/fusion/estimator.hpp) runs
// on the gateway's sensor topics; this file converts their IDL samples, publishes
// aras/state/vehicle at each IMU sample (stamped with that sample's time), and reports the
// estimate's state, the innovation statistics and lost inputs in aras/health.
//   aras-fusion [--config FILE]      (default config/fusion/fusion.yaml)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "aras/fusion/estimator.hpp"
#include "aras/msg/sensorPubSubTypes.h"
#include "aras/msg/statePubSubTypes.h"
#include "aras/road/map.hpp"
#include "aras/runtime/log.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/run_node.hpp"

namespace {

using namespace aras::fusion;
using aras::runtime::HealthState;

constexpr double kHealthPeriod = 0.1;  // how often inputs and the estimate are judged [s]
constexpr double kDelayWindow = 1.0;   // the state delay metric is the worst of this long [s]

double seconds(const aras::msg::Header& header) {
  return static_cast<double>(header.stamp_ns()) * 1e-9;
}

ImuSample to_core(const aras::msg::Imu& m) {
  ImuSample s;
  s.time = seconds(m.header());
  s.rate[0] = m.roll_rate();
  s.rate[1] = m.pitch_rate();
  s.rate[2] = m.yaw_rate();
  s.accel[0] = m.accel_x();
  s.accel[1] = m.accel_y();
  s.accel[2] = m.accel_z();
  s.rates_valid = m.rates_valid();
  s.accel_valid = m.accel_valid();
  return s;
}

WheelSample to_core(const aras::msg::VehicleSensors& m) {
  WheelSample s;
  s.time = seconds(m.header());
  s.front = m.front_wheel_speed();
  s.rear = m.rear_wheel_speed();
  s.valid = m.wheel_speeds_valid();
  s.abs_active = m.abs_active();
  s.front_brake_pressure = m.front_brake_pressure();
  s.rear_brake_pressure = m.rear_brake_pressure();
  return s;
}

GnssSample to_core(const aras::msg::Gnss& m) {
  GnssSample s;
  s.time = seconds(m.header());
  s.latitude_deg = m.latitude_deg();
  s.longitude_deg = m.longitude_deg();
  s.speed = m.speed();
  s.course = m.course();
  s.horizontal_accuracy = m.horizontal_accuracy();
  s.valid = m.valid();
  return s;
}

void to_idl(const Estimate& e, bool inputs_fresh, aras::msg::VehicleState& m) {
  m.x(e.x);
  m.y(e.y);
  m.yaw(e.yaw);
  m.speed(e.speed);
  m.accel_x(e.accel_x);
  m.yaw_rate(e.yaw_rate);
  m.yaw_accel(e.yaw_accel);
  m.roll(e.roll);
  m.roll_rate(e.roll_rate);
  m.latitude_deg(e.latitude_deg);
  m.longitude_deg(e.longitude_deg);
  m.valid(e.valid && inputs_fresh);
  m.position_std(e.position_std);
  m.yaw_std(e.yaw_std);
  m.speed_std(e.speed_std);
  m.roll_std(e.roll_std);
}

// The map whose geoReference places GNSS fixes: `map` if the file sets one (a launch file's
// other road), else the digital road's (`road_file`'s `map`), so that the two cannot disagree.
std::unique_ptr<aras::road::GeoProjection> projection_of(const aras::runtime::ConfigNode& config) {
  const std::filesystem::path dir = std::filesystem::path(config.file()).parent_path();
  std::filesystem::path road_file(config.text("road_file"));
  if (road_file.is_relative()) road_file = dir / road_file;
  std::filesystem::path map;
  if (config.has("map")) {
    map = config.text("map");
    if (map.is_relative()) map = dir / map;
  } else {
    const auto road = aras::runtime::ConfigNode::load_file(road_file.lexically_normal().string());
    for (const std::string& key : road.keys())
      if (key != "map") road.skip(key);
    map = road.text("map");
    road.finish();
    if (map.is_relative()) map = road_file.parent_path() / map;
  }
  const aras::road::Map parsed = aras::road::load_opendrive(map.lexically_normal().string());
  return std::make_unique<aras::road::GeoProjection>(parsed.header);
}

}  // namespace

int main(int argc, char** argv) {
  return aras::runtime::run_node(
      argc, argv, "aras-fusion", "fusion/fusion.yaml", [](const aras::runtime::ConfigNode& config) {
        const FusionOptions options = load_fusion_options(config);
        const auto projection = projection_of(config);
        const auto node_options = aras::runtime::load_node_options(config, "fusion");
        config.finish();

        aras::runtime::Node node(node_options);
        Estimator estimator(options, projection.get());
        auto& state_writer = node.advertise(aras::bus::kVehicleState);
        aras::msg::VehicleState state;
        double worst_state_delay = 0.0;  // IMU sample to its state's publication [s]
        double delay_window_end = kDelayWindow;
        auto& wheels = node.subscribe(
            aras::bus::kVehicleSensors,
            [&](const aras::msg::VehicleSensors& m) { estimator.wheels(to_core(m)); });
        node.subscribe(
            aras::bus::kGnss, [&](const aras::msg::Gnss& m) { estimator.gnss(to_core(m)); },
            aras::runtime::Node::InputRole::kOptional);
        auto& imu = node.subscribe(aras::bus::kImu, [&](const aras::msg::Imu& m) {
          estimator.imu(to_core(m));
          // The wheels give the speed: without them the state is not one to plan on.
          to_idl(estimator.estimate(), wheels.why_stale().empty(), state);
          state_writer.publish(state, m.header().stamp_ns());
          worst_state_delay = std::max(worst_state_delay, node.now() - seconds(m.header()));
        });
        node.every(kHealthPeriod, [&] {
          const Estimate& e = estimator.estimate();
          const InnovationStatistics s = estimator.take_statistics();
          node.set_metric("imu normalized innovation squared [-]", s.imu);
          node.set_metric("wheels normalized innovation squared [-]", s.wheels);
          node.set_metric("gnss normalized innovation squared [-]", s.gnss);
          node.set_metric("gnss fixes refused [-]", static_cast<double>(s.gnss_rejected));
          node.set_metric("position std [m]", e.position_std);
          node.set_metric("roll std [rad]", e.roll_std);
          if (node.now() >= delay_window_end) {
            node.set_metric("IMU sample to state, worst of 1 s [s]", worst_state_delay);
            worst_state_delay = 0.0;
            delay_window_end = node.now() + kDelayWindow;
          }
          if (!imu.why_stale().empty()) {
            node.set_health(HealthState::kDegraded, "UNAVAILABLE: IMU lost");
          } else if (!wheels.why_stale().empty()) {
            node.set_health(HealthState::kDegraded, "UNAVAILABLE: wheel speeds lost");
          } else if (!e.valid) {
            node.set_health(HealthState::kDegraded, "UNAVAILABLE: " + e.reason);
          } else if (e.degraded) {
            node.set_health(HealthState::kDegraded, e.reason);
          } else {
            node.set_health(HealthState::kOk, "");
          }
        });
        return node.spin();
      });
}
