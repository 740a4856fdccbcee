#include "aras/runtime/bus.hpp"

namespace aras::runtime {

const TopicInfo* find_bus_topic(std::string_view name) {
  for (const auto& topic : bus::kTopics) {
    if (topic.name == name) return &topic;
  }
  return nullptr;
}

std::string_view to_string(QosClass qos) {
  switch (qos) {
    case QosClass::kPeriodic:
      return "periodic";
    case QosClass::kEvent:
      return "event";
    case QosClass::kHealth:
      return "health";
  }
  return "unknown";
}

}  // namespace aras::runtime
