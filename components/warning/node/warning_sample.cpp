#include "aras/warning/warning_sample.hpp"

namespace aras::warning {

msg::WarningLevel to_idl(WarningLevel level) {
  switch (level) {
    case WarningLevel::kNone:
      return msg::WARNING_LEVEL_NONE;
    case WarningLevel::kCautionary:
      return msg::WARNING_LEVEL_CAUTIONARY;
    case WarningLevel::kImminent:
      return msg::WARNING_LEVEL_IMMINENT;
    case WarningLevel::kUnavailable:
      return msg::WARNING_LEVEL_UNAVAILABLE;
  }
  return msg::WARNING_LEVEL_UNAVAILABLE;
}

WarningLevel from_idl(msg::WarningLevel level) {
  switch (level) {
    case msg::WARNING_LEVEL_NONE:
      return WarningLevel::kNone;
    case msg::WARNING_LEVEL_CAUTIONARY:
      return WarningLevel::kCautionary;
    case msg::WARNING_LEVEL_IMMINENT:
      return WarningLevel::kImminent;
    case msg::WARNING_LEVEL_UNAVAILABLE:
      return WarningLevel::kUnavailable;
  }
  return WarningLevel::kUnavailable;
}

void to_idl(const FunctionWarning& warning, msg::ArasFunction function, msg::Warning& out) {
  out.function(function);
  out.level(to_idl(warning.level));
  out.risk_index(warning.risk_index);
  out.distance_to_event(warning.distance_to_event);
  out.time_to_event(warning.time_to_event);
  out.recommended_accel(warning.recommended_accel);
  out.reason(warning.reason);
}

msg::Warning instance_key(msg::ArasFunction function) {
  msg::Warning key;
  key.function(function);
  return key;
}

}  // namespace aras::warning
