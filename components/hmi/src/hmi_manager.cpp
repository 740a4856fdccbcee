#include "aras/hmi/hmi_manager.hpp"

#include <algorithm>
#include <cstdio>

namespace aras::hmi {

namespace {

constexpr std::array<ArasFunction, kFunctionCount> kAll = {
    ArasFunction::kCurveWarning, ArasFunction::kSpeedAlert, ArasFunction::kFrontalCollisionWarning,
    ArasFunction::kIntersectionSupport, ArasFunction::kLaneChangeSupport};

std::size_t index(ArasFunction f) { return static_cast<std::size_t>(f); }

// At equal level: a collision ahead comes first, then the curve, then the speed limit.
int priority(ArasFunction f) {
  switch (f) {
    case ArasFunction::kFrontalCollisionWarning:
      return 4;
    case ArasFunction::kCurveWarning:
      return 3;
    case ArasFunction::kSpeedAlert:
      return 2;
    case ArasFunction::kIntersectionSupport:
      return 1;
    case ArasFunction::kLaneChangeSupport:
      return 0;
  }
  return 0;
}

int rank(WarningLevel level) {
  switch (level) {
    case WarningLevel::kNone:
      return 0;
    case WarningLevel::kUnavailable:
      return 1;
    case WarningLevel::kCautionary:
      return 2;
    case WarningLevel::kImminent:
      return 3;
  }
  return 0;
}

int urgency(ArasFunction f, WarningLevel level) { return rank(level) * 10 + priority(f); }

bool warns(WarningLevel level) {
  return level == WarningLevel::kCautionary || level == WarningLevel::kImminent;
}

Icon icon_of(ArasFunction f) {
  switch (f) {
    case ArasFunction::kCurveWarning:
      return Icon::kCurveAhead;
    case ArasFunction::kSpeedAlert:
      return Icon::kSpeedLimit;
    case ArasFunction::kFrontalCollisionWarning:
      return Icon::kFrontalCollision;
    case ArasFunction::kIntersectionSupport:
    case ArasFunction::kLaneChangeSupport:
      return Icon::kOff;  // no icon of their own on this display: haptics only
  }
  return Icon::kOff;
}

bool operator==(const DeviceAction& a, const DeviceAction& b) {
  return a.colour == b.colour && a.blink == b.blink && a.throttle_haptic == b.throttle_haptic &&
         a.glove_vibration == b.glove_vibration && a.helmet_vibration == b.helmet_vibration;
}

// `from`'s colour and blink, with its intensities `fraction` (0..1) of the way to `to`'s.
DeviceAction toward(const DeviceAction& from, const DeviceAction& to, double fraction) {
  DeviceAction a = from;
  a.throttle_haptic += fraction * (to.throttle_haptic - from.throttle_haptic);
  a.glove_vibration += fraction * (to.glove_vibration - from.glove_vibration);
  a.helmet_vibration += fraction * (to.helmet_vibration - from.helmet_vibration);
  return a;
}

bool same(const HmiCommand& a, const HmiCommand& b) {
  return a.function == b.function && a.level == b.level && a.active == b.active &&
         a.unavailable == b.unavailable && a.reason == b.reason && a.icon == b.icon &&
         a.devices == b.devices;
}

}  // namespace

const char* to_string(ArasFunction function) {
  switch (function) {
    case ArasFunction::kCurveWarning:
      return "curve_warning";
    case ArasFunction::kSpeedAlert:
      return "speed_alert";
    case ArasFunction::kFrontalCollisionWarning:
      return "frontal_collision_warning";
    case ArasFunction::kIntersectionSupport:
      return "intersection_support";
    case ArasFunction::kLaneChangeSupport:
      return "lane_change_support";
  }
  return "?";
}

const char* to_string(Icon icon) {
  switch (icon) {
    case Icon::kOff:
      return "off";
    case Icon::kCurveAhead:
      return "curve_ahead";
    case Icon::kSpeedLimit:
      return "speed_limit";
    case Icon::kFrontalCollision:
      return "frontal_collision";
    case Icon::kSystemUnavailable:
      return "system_unavailable";
  }
  return "?";
}

const char* to_string(Colour colour) {
  switch (colour) {
    case Colour::kNone:
      return "none";
    case Colour::kOrange:
      return "orange";
    case Colour::kRed:
      return "red";
  }
  return "?";
}

HmiManager::HmiManager(const HmiOptions& options) : options_(options) {
  for (HmiCommand* c : {&command_, &previous_}) {
    c->active.reserve(kFunctionCount);
    c->unavailable.reserve(kFunctionCount);
    c->reason.reserve(256);
  }
  for (FunctionState& f : functions_) f.reason.reserve(256);
}

void HmiManager::on_warning(double now, const FunctionWarning& warning) {
  FunctionState& f = functions_[index(warning.function)];
  f.level = warning.level;
  f.risk_index = warning.risk_index;
  f.reason = warning.reason;
  f.last_seen = now;
}

WarningLevel HmiManager::level_of(ArasFunction f, double now) const {
  const FunctionState& s = functions_[index(f)];
  const bool silent = s.last_seen < 0.0 || now - s.last_seen > options_.silent_after;
  if (silent)
    return options_.functions[index(f)].expected ? WarningLevel::kUnavailable : WarningLevel::kNone;
  return s.level;
}

void HmiManager::reason_of(ArasFunction f, double now, std::string& out) const {
  const FunctionState& s = functions_[index(f)];
  out = to_string(f);
  if (s.last_seen < 0.0) {
    out += ": not heard yet";
  } else if (now - s.last_seen > options_.silent_after) {
    char silence[64];
    std::snprintf(silence, sizeof silence, ": silent for %.2f s", now - s.last_seen);
    out += silence;
  } else if (!s.reason.empty()) {
    out += ": ";
    out += s.reason;
  }
}

bool HmiManager::update(double now) {
  std::array<WarningLevel, kFunctionCount> levels{};
  for (const ArasFunction f : kAll) levels[index(f)] = level_of(f, now);

  // What arbitration asks for now.
  ArasFunction desired_function = ArasFunction::kCurveWarning;
  WarningLevel desired_level = WarningLevel::kNone;
  for (const ArasFunction f : kAll) {
    const WarningLevel level = levels[index(f)];
    const bool candidate = warns(level) || (level == WarningLevel::kUnavailable &&
                                            options_.functions[index(f)].show_unavailable);
    if (candidate && urgency(f, level) > urgency(desired_function, desired_level)) {
      desired_function = f;
      desired_level = level;
    }
  }
  // Anything more urgent at once; anything else once the shown one has had its minimum time.
  const bool unchanged = desired_function == shown_function_ && desired_level == shown_level_;
  if (!unchanged &&
      (urgency(desired_function, desired_level) > urgency(shown_function_, shown_level_) ||
       now - shown_since_ >= options_.min_display_time)) {
    shown_function_ = desired_function;
    shown_level_ = desired_level;
    shown_since_ = now;
  }

  std::swap(previous_, command_);
  HmiCommand& c = command_;
  c.function = shown_function_;
  c.level = shown_level_;
  c.active.clear();
  c.unavailable.clear();
  for (const ArasFunction f : kAll) {
    if (warns(levels[index(f)]) && f != shown_function_) c.active.push_back(f);
    if (levels[index(f)] == WarningLevel::kUnavailable) c.unavailable.push_back(f);
  }
  std::sort(c.active.begin(), c.active.end(), [&](ArasFunction a, ArasFunction b) {
    return urgency(a, levels[index(a)]) > urgency(b, levels[index(b)]);
  });
  if (shown_level_ == WarningLevel::kNone)
    c.reason.clear();
  else
    reason_of(shown_function_, now, c.reason);
  drive_devices(levels[index(shown_function_)]);
  const bool changed = first_update_ || !same(command_, previous_);
  first_update_ = false;
  return changed;
}

double HmiManager::risk_fraction(WarningLevel function_level) const {
  const std::optional<RiskRange>& range = options_.functions[index(command_.function)].risk;
  // Held above its function's level (the minimum display time), the level shown has no risk of
  // its own: a function that has cleared must not push harder meanwhile.
  if (!range || function_level != command_.level) return 0.0;
  const double fraction =
      (functions_[index(command_.function)].risk_index - range->low) / (range->high - range->low);
  return fraction > 0.0 ? std::min(fraction, 1.0) : 0.0;  // a NaN risk: the low end
}

void HmiManager::drive_devices(WarningLevel function_level) {
  HmiCommand& c = command_;
  c.devices = DeviceAction{};
  c.icon = Icon::kOff;
  if (options_.setup.log_only) return;
  switch (c.level) {
    case WarningLevel::kNone:
      return;
    case WarningLevel::kUnavailable:
      c.icon = Icon::kSystemUnavailable;
      c.devices.colour = Colour::kOrange;
      return;
    case WarningLevel::kCautionary:
      c.icon = icon_of(c.function);
      c.devices =
          toward(options_.setup.cautionary, options_.setup.imminent, risk_fraction(function_level));
      return;
    case WarningLevel::kImminent:
      c.icon = icon_of(c.function);
      c.devices = options_.setup.imminent;
      return;
  }
}

}  // namespace aras::hmi
