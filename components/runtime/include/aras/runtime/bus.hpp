// The ARAS bus: every public topic, its IDL type, producer, nominal rate and QoS class. This table
// and config/dds/aras_profiles.xml (one writer and one reader profile per topic, named after the
// topic) are the bus's definition; tests/runtime/qos_profiles_test.cpp checks that they agree.
#pragma once

#include <array>
#include <string_view>

namespace aras::runtime {

enum class QosClass {
  kPeriodic,  // sensor and state streams: best effort, keep last 1, deadline 2-3 periods
  kEvent,     // plans, warnings, commands: reliable, keep last 1, deadline where periodic
  kHealth,    // health and availability: reliable, transient local, keep last 1 per instance
};

struct TopicInfo {
  std::string_view name;       // DDS topic name, also the name of its XML QoS profiles
  std::string_view type_name;  // fully qualified IDL type
  std::string_view producer;   // component that writes it
  double rate_hz;              // nominal publication rate [Hz], 0 = on change
  QosClass qos;
};

inline constexpr std::array<TopicInfo, 10> kBusTopics{{
    {"aras/sensor/imu", "aras::msg::Imu", "gateway", 100.0, QosClass::kPeriodic},
    {"aras/sensor/gnss", "aras::msg::Gnss", "gateway", 10.0, QosClass::kPeriodic},
    {"aras/sensor/vehicle", "aras::msg::VehicleSensors", "gateway", 50.0, QosClass::kPeriodic},
    {"aras/sensor/radar", "aras::msg::Radar", "gateway", 20.0, QosClass::kPeriodic},
    {"aras/state/vehicle", "aras::msg::VehicleState", "fusion", 100.0, QosClass::kPeriodic},
    {"aras/road/ahead", "aras::msg::RoadAhead", "road", 10.0, QosClass::kPeriodic},
    {"aras/cw/preview", "aras::msg::PreviewManoeuvre", "cw", 10.0, QosClass::kEvent},
    {"aras/warning", "aras::msg::Warning", "cw, speed alert, fcw", 10.0, QosClass::kEvent},
    {"aras/hmi/command", "aras::msg::HmiCommand", "hmi", 10.0, QosClass::kEvent},
    {"aras/health", "aras::msg::Health", "every node", 1.0, QosClass::kHealth},
}};

// nullptr when `name` is not a bus topic.
const TopicInfo* find_bus_topic(std::string_view name);

std::string_view to_string(QosClass qos);

}  // namespace aras::runtime
