#include <optional>
#include <string>
#include <vector>

#include "aras/hmi/hmi_manager.hpp"

namespace aras::hmi {

namespace {

DeviceAction load_action(const runtime::ConfigNode& c) {
  DeviceAction a;
  const std::string colour = c.has("colour") ? c.choice("colour", {"none", "orange", "red"}) : "";
  a.colour = colour == "orange" ? Colour::kOrange : colour == "red" ? Colour::kRed : Colour::kNone;
  a.blink = c.flag_or("blink", false);
  a.throttle_haptic = c.number_or("throttle_haptic", 0.0, 0.0, 1.0);
  a.glove_vibration = c.number_or("glove_vibration", 0.0, 0.0, 1.0);
  a.helmet_vibration = c.number_or("helmet_vibration", 0.0, 0.0, 1.0);
  return a;
}

// Both ends by name, so that each is range-checked and a bad one reported by its key.
std::optional<RiskRange> load_risk_range(const runtime::ConfigNode& function) {
  if (!function.has("risk")) return std::nullopt;
  const runtime::ConfigNode c = function.child("risk");
  RiskRange r;
  r.low = c.number("low", 0.0, 100.0);
  r.high = c.number("high", 0.0, 100.0);
  if (r.high <= r.low) throw runtime::ConfigError(c.where("high") + ": must be above low");
  return r;
}

HmiSetup load_setup(const runtime::ConfigNode& c, const std::string& name) {
  HmiSetup s;
  s.name = name;
  s.log_only = c.flag_or("log_only", false);
  if (s.log_only) return s;
  s.cautionary = load_action(c.child("cautionary"));
  s.imminent = load_action(c.child("imminent"));
  return s;
}

}  // namespace

HmiOptions load_hmi_options(const runtime::ConfigNode& config, double deadline) {
  HmiOptions o;
  o.rate = config.number("rate", 1.0, 100.0);
  o.check_rate = config.number("check_rate", 10.0, 1000.0);
  o.min_display_time = config.number("min_display_time", 0.0, 10.0);
  o.silent_after = config.number("silent_after", 0.01, deadline);

  const runtime::ConfigNode functions = config.child("functions");
  for (const std::string& key : functions.keys()) {
    std::size_t i = 0;
    while (i < kFunctionCount && key != to_string(static_cast<ArasFunction>(i))) ++i;
    if (i == kFunctionCount) {
      throw runtime::ConfigError(functions.where(key) +
                                 ": not an ARAS function (curve_warning, speed_alert, "
                                 "frontal_collision_warning, intersection_support, "
                                 "lane_change_support)");
    }
    const runtime::ConfigNode function = functions.child(key);
    o.functions[i].expected = true;
    o.functions[i].show_unavailable = function.flag_or("show_unavailable", false);
    o.functions[i].risk = load_risk_range(function);
  }

  const runtime::ConfigNode setups = config.child("setups");
  const std::vector<std::string> names = setups.keys();
  const std::string chosen = config.choice("setup", names);
  for (const std::string& name : names) {
    const HmiSetup setup = load_setup(setups.child(name), name);
    if (name == chosen) o.setup = setup;
  }
  return o;
}

}  // namespace aras::hmi
