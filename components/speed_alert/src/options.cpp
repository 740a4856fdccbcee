#include "aras/speed_alert/speed_alert.hpp"

namespace aras::speed_alert {

SpeedAlertOptions load_speed_alert_options(const runtime::ConfigNode& config) {
  SpeedAlertOptions o;
  o.rate = config.number("rate", 1.0, 100.0);
  o.tolerance = config.number("tolerance", 0.1, 10.0);
  o.hysteresis = config.number("hysteresis", 0.0, 5.0);
  o.hold_time = config.number("hold_time", 0.0, 10.0);
  o.comfortable_decel = config.number("comfortable_decel", 0.3, 6.0);
  o.reaction_time = config.number("reaction_time", 0.0, 5.0);
  o.look_ahead = config.number("look_ahead", 10.0, 5000.0);
  o.full_risk_overspeed = config.number("full_risk_overspeed", 0.1, 50.0);
  return o;
}

}  // namespace aras::speed_alert
