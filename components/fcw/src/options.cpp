#include "aras/fcw/collision_warning.hpp"

namespace aras::fcw {

FcwOptions load_fcw_options(const runtime::ConfigNode& config) {
  FcwOptions o;
  o.rate = config.number("rate", 1.0, 100.0);
  o.reaction_time = config.number("reaction_time", 0.0, 3.0);
  o.cautionary_decel = config.number("cautionary_decel", 0.5, 6.0);
  // 0.68 g: ISO 15623's latest imminent warning on a dry road.
  o.imminent_decel = config.number("imminent_decel", 0.5, 0.68 * 9.81);
  if (!(o.imminent_decel > o.cautionary_decel)) {
    throw runtime::ConfigError(config.where("imminent_decel") + ": must exceed cautionary_decel");
  }
  o.hysteresis = config.number("hysteresis", 0.0, 3.0);
  o.hold_time = config.number("hold_time", 0.0, 10.0);
  o.full_risk_decel = config.number("full_risk_decel", 1.0, 20.0);
  o.range_rate_noise = config.number("range_rate_noise", 0.001, 5.0);
  o.relative_jerk_noise = config.number("relative_jerk_noise", 0.1, 100.0);
  o.lane_margin = config.number("lane_margin", 0.0, 3.0);
  o.fallback_lane_width = config.number("fallback_lane_width", 1.0, 10.0);
  return o;
}

}  // namespace aras::fcw
