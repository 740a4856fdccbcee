// The HMI manager: the paper's action layer. Every ARAS function publishes its own warning; the
// manager chooses the one the rider is shown and drives the devices for it (the display's icon,
// the haptic throttle, the vibrating glove and helmet) as the configured setup of the paper's
// Table 1 says, CAUTIONARY's intensities rising with the function's risk index where a range is
// configured (the paper's throttle resists more as the risk grows). Arbitration: IMMINENT over
// CAUTIONARY, and at equal level frontal collision over curve warning over speed alert; when
// nothing warns and an announced function (the curve warning) cannot judge, the "system
// unavailable" icon. A function that goes silent counts as unavailable, by name. What is shown
// stays at least a minimum time, so that an icon never flickers, but anything more urgent replaces
// it at once. No DDS: the node converts samples to these structs and publishes the command when
// update() says it changed.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aras/runtime/config.hpp"
#include "aras/warning/level_filter.hpp"

namespace aras::hmi {

using warning::WarningLevel;

// The functions of aras/warning (idl/warning.idl ArasFunction), in its order.
enum class ArasFunction {
  kCurveWarning,
  kSpeedAlert,
  kFrontalCollisionWarning,
  kIntersectionSupport,
  kLaneChangeSupport
};
constexpr std::size_t kFunctionCount = 5;

// "curve_warning", "speed_alert", "frontal_collision_warning", "intersection_support",
// "lane_change_support": the names configuration files and reasons use.
const char* to_string(ArasFunction function);

// The display's icons and colours (idl/hmi.idl).
enum class Icon { kOff, kCurveAhead, kSpeedLimit, kFrontalCollision, kSystemUnavailable };
enum class Colour { kNone, kOrange, kRed };
const char* to_string(Icon icon);      // "off", "curve_ahead", ..., "system_unavailable"
const char* to_string(Colour colour);  // "none", "orange", "red"

// What one warning level drives. Intensities 0 (off) to 1 (full).
struct DeviceAction {
  Colour colour = Colour::kNone;
  bool blink = false;             // the icon blinks [-]
  double throttle_haptic = 0.0;   // resistance the haptic throttle adds [-] 0..1
  double glove_vibration = 0.0;   // [-] 0..1
  double helmet_vibration = 0.0;  // [-] 0..1
};

// One setup of Table 1: what CAUTIONARY and IMMINENT drive. `log_only` (the "off" setup, the
// baseline rides of Fig. 10): the choice is made and published, but no device is driven.
struct HmiSetup {
  std::string name;
  bool log_only = false;
  DeviceAction cautionary;
  DeviceAction imminent;
};

// The span of a function's risk index over which its CAUTIONARY intensities rise from the setup's
// cautionary ones to its imminent ones, Table 1's two levels staying the end points.
struct RiskRange {
  double low = 0.0;     // at or below: the cautionary intensities [%] 0..100
  double high = 100.0;  // at or above: the imminent intensities [%] above low, up to 100
};

struct FunctionOptions {
  bool expected = false;  // on this vehicle's bus: its silence makes it unavailable [-]
  // Its UNAVAILABLE shows the "system unavailable" icon when nothing warns (the curve warning)
  bool show_unavailable = false;
  // Without one its CAUTIONARY drives the cautionary intensities whatever its risk index
  std::optional<RiskRange> risk;
};

struct HmiOptions {
  double rate = 10.0;  // aras/hmi/command samples per second when nothing changes [Hz] 1..100
  // How often silence and the minimum display time are judged between samples [Hz] 10..1000
  double check_rate = 100.0;
  // What is shown stays at least this long unless something more urgent comes [s] 0..10
  double min_display_time = 1.0;
  // A function without a warning sample for this long is silent, hence unavailable: 2.5 of a
  // 10 Hz function's periods, so that a lost function is shown within 0.3 s [s], at most the
  // deadline of aras/warning (idl/bus.yaml)
  double silent_after = 0.25;
  HmiSetup setup;  // the setup chosen (`setup:`) among `setups:`
  std::array<FunctionOptions, kFunctionCount> functions{};
};

// The keys of config/hmi/hmi.yaml other than `node:`; `silent_after` at most `deadline` (the
// bus's for aras/warning) [s]. A bad key throws runtime::ConfigError naming file and key.
HmiOptions load_hmi_options(const runtime::ConfigNode& config, double deadline);

// One sample of a function's instance of aras/warning.
struct FunctionWarning {
  ArasFunction function = ArasFunction::kCurveWarning;
  WarningLevel level = WarningLevel::kNone;
  double risk_index = 0.0;  // the function's risk measure, 0 (none) to 100 [%]
  std::string reason;       // why UNAVAILABLE, or what raised the level [-]
};

// What the devices do now (aras/hmi/command).
struct HmiCommand {
  ArasFunction function = ArasFunction::kCurveWarning;  // whose warning is shown [-]
  WarningLevel level = WarningLevel::kNone;  // as shown (held: maybe above the function's now)
  std::vector<ArasFunction> active;          // the others warning now, most urgent first [-]
  std::vector<ArasFunction> unavailable;     // UNAVAILABLE or silent, in enum order [-]
  std::string reason;                        // the shown function's, or its silence [-]
  Icon icon = Icon::kOff;
  DeviceAction devices;  // the setup's for the level shown, at CAUTIONARY by the risk index too
};

class HmiManager {
 public:
  explicit HmiManager(const HmiOptions& options);

  // A warning sample arrived at `now` (the node's clock) [s].
  void on_warning(double now, const FunctionWarning& warning);
  // Arbitrates at `now` [s]; true when the command differs from the last update()'s.
  bool update(double now);
  const HmiCommand& command() const { return command_; }
  const HmiOptions& options() const { return options_; }

 private:
  struct FunctionState {
    WarningLevel level = WarningLevel::kNone;
    double risk_index = 0.0;  // [%]
    std::string reason;
    double last_seen = -1.0;  // -1: never [s]
  };
  // The level `f` counts with at `now`: its own, or UNAVAILABLE when expected and silent.
  WarningLevel level_of(ArasFunction f, double now) const;
  // The reason for `f`'s level at `now`, into `out`.
  void reason_of(ArasFunction f, double now, std::string& out) const;
  // How far the shown function's risk index has come across its RiskRange, 0..1, given the level
  // that function is at now.
  double risk_fraction(WarningLevel function_level) const;
  void drive_devices(WarningLevel function_level);

  HmiOptions options_;
  std::array<FunctionState, kFunctionCount> functions_{};
  ArasFunction shown_function_ = ArasFunction::kCurveWarning;
  WarningLevel shown_level_ = WarningLevel::kNone;
  double shown_since_ = -1e300;  // [s]
  HmiCommand command_;
  HmiCommand previous_;
  bool first_update_ = true;
};

}  // namespace aras::hmi
