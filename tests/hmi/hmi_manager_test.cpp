// The HMI manager's rules on the shipped configuration: arbitration by level then function,
// the setups of Table 1, intensities by risk index, the minimum display time, silence as
// unavailability by name.
#include "aras/hmi/hmi_manager.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace aras::hmi {
namespace {

constexpr double kDeadline = 0.3;  // aras/warning's [s]

// The shipped file, with another `setup:` where a test asks for one.
HmiOptions shipped(const std::string& setup = "effective") {
  std::ifstream in(ARAS_HMI_CONFIG);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string key = "setup: effective";
  const auto at = yaml.find(key);
  if (at == std::string::npos) throw std::runtime_error("hmi.yaml: no `setup: effective`");
  yaml.replace(at, key.size(), "setup: " + setup);
  const auto config = runtime::ConfigNode::from_string(yaml, ARAS_HMI_CONFIG);
  config.skip("node");
  HmiOptions o = load_hmi_options(config, kDeadline);
  config.finish();
  return o;
}

FunctionWarning warning(ArasFunction f, WarningLevel level, const std::string& reason = "") {
  return {f, level, 0.0, reason};
}

// A curve warning at `level` with risk index `risk` [%].
FunctionWarning curve(WarningLevel level, double risk) {
  return {ArasFunction::kCurveWarning, level, risk, ""};
}

// The configuration's error message, or "" when it loads.
std::string config_error(const std::string& yaml) {
  try {
    const auto config = runtime::ConfigNode::from_string(yaml, "hmi.yaml");
    load_hmi_options(config, kDeadline);
    config.finish();
  } catch (const runtime::ConfigError& e) {
    return e.what();
  }
  return "";
}

// A file whose setup drives every device at both levels, each between its own ends.
const std::string kEveryDevice =
    "rate: 10\ncheck_rate: 100\nmin_display_time: 1\nsilent_after: 0.25\nsetup: all\n"
    "setups: {all: {cautionary: {colour: orange, throttle_haptic: 0.2, glove_vibration: 0.3, "
    "helmet_vibration: 0.1}, imminent: {colour: red, blink: true, throttle_haptic: 0.8, "
    "glove_vibration: 0.9, helmet_vibration: 0.5}}}\n";

// kEveryDevice with the curve warning's risk range from 40 to 60 % and the speed alert without.
HmiOptions every_device() {
  const auto config = runtime::ConfigNode::from_string(
      kEveryDevice + "functions: {curve_warning: {risk: {low: 40, high: 60}}, speed_alert: {}}\n",
      "hmi.yaml");
  HmiOptions o = load_hmi_options(config, kDeadline);
  config.finish();
  return o;
}

// The shown devices after a curve warning at `level` and `risk` [%] at `now` [s], the speed
// alert quiet.
DeviceAction devices_at(HmiManager& m, double now, WarningLevel level, double risk) {
  m.on_warning(now, curve(level, risk));
  m.on_warning(now, warning(ArasFunction::kSpeedAlert, WarningLevel::kNone));
  m.update(now);
  return m.command().devices;
}

// Every expected function speaking at `now` with NONE, except those given.
void all_quiet(HmiManager& m, double now) {
  for (ArasFunction f : {ArasFunction::kCurveWarning, ArasFunction::kSpeedAlert,
                         ArasFunction::kFrontalCollisionWarning})
    m.on_warning(now, warning(f, WarningLevel::kNone));
}

TEST(HmiManager, NothingWarnsNothingShown) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  EXPECT_TRUE(m.update(0.0));
  EXPECT_EQ(m.command().level, WarningLevel::kNone);
  EXPECT_EQ(m.command().icon, Icon::kOff);
  EXPECT_TRUE(m.command().unavailable.empty());
  EXPECT_FALSE(m.update(0.05)) << "unchanged";
}

TEST(HmiManager, EffectiveSetupIsTheGloveAndABlinkingRedIconWhenImminent) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kCautionary, "jerk"));
  ASSERT_TRUE(m.update(0.0));
  const HmiCommand& c = m.command();
  EXPECT_EQ(c.function, ArasFunction::kCurveWarning);
  EXPECT_EQ(c.level, WarningLevel::kCautionary);
  EXPECT_EQ(c.icon, Icon::kCurveAhead);
  EXPECT_EQ(c.devices.colour, Colour::kOrange);
  EXPECT_FALSE(c.devices.blink);
  EXPECT_GT(c.devices.glove_vibration, 0.0);
  EXPECT_EQ(c.devices.throttle_haptic, 0.0);
  EXPECT_EQ(c.reason, "curve_warning: jerk");
  m.on_warning(0.1, warning(ArasFunction::kCurveWarning, WarningLevel::kImminent));
  ASSERT_TRUE(m.update(0.1)) << "more urgent: at once, whatever the minimum display time";
  EXPECT_EQ(c.devices.colour, Colour::kRed);
  EXPECT_TRUE(c.devices.blink);
  EXPECT_GT(c.devices.glove_vibration, 0.4);
}

TEST(HmiManager, AcceptanceSetupIsTheHapticThrottleAndAConstantIcon) {
  HmiManager m(shipped("acceptance"));
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kCautionary));
  m.update(0.0);
  EXPECT_EQ(m.command().devices.colour, Colour::kOrange);
  EXPECT_GT(m.command().devices.throttle_haptic, 0.0);
  EXPECT_EQ(m.command().devices.glove_vibration, 0.0);
  m.on_warning(0.1, warning(ArasFunction::kCurveWarning, WarningLevel::kImminent));
  m.update(0.1);
  EXPECT_EQ(m.command().devices.colour, Colour::kRed);
  EXPECT_FALSE(m.command().devices.blink);
  EXPECT_GT(m.command().devices.throttle_haptic, 0.4);
}

TEST(HmiManager, OffSetupChoosesAndPublishesButDrivesNoDevice) {
  HmiManager m(shipped("off"));
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kImminent));
  EXPECT_TRUE(m.update(0.0));
  EXPECT_EQ(m.command().function, ArasFunction::kCurveWarning);
  EXPECT_EQ(m.command().level, WarningLevel::kImminent);
  EXPECT_EQ(m.command().icon, Icon::kOff);
  EXPECT_EQ(m.command().devices.colour, Colour::kNone);
  EXPECT_EQ(m.command().devices.throttle_haptic + m.command().devices.glove_vibration, 0.0);
  m.on_warning(2.0, curve(WarningLevel::kCautionary, 60.0));
  m.update(2.0);
  EXPECT_EQ(m.command().level, WarningLevel::kCautionary);
  const DeviceAction& d = m.command().devices;
  EXPECT_EQ(d.throttle_haptic + d.glove_vibration + d.helmet_vibration, 0.0)
      << "no device whatever the risk";
}

TEST(HmiManager, ShippedFileRampsTheCurveAndCollisionWarningsBetweenTheirThresholdsRisks) {
  const HmiOptions o = shipped();
  const auto range = [&](ArasFunction f) { return o.functions[static_cast<std::size_t>(f)].risk; };
  for (const ArasFunction f :
       {ArasFunction::kCurveWarning, ArasFunction::kFrontalCollisionWarning}) {
    ASSERT_TRUE(range(f).has_value()) << to_string(f);
    // The risk index at CAUTIONARY's -3 m/s^3 (3 m/s^2) and IMMINENT's -5 (5), of a full 8.
    EXPECT_DOUBLE_EQ(range(f)->low, 37.5) << to_string(f);
    EXPECT_DOUBLE_EQ(range(f)->high, 62.5) << to_string(f);
  }
  EXPECT_FALSE(range(ArasFunction::kSpeedAlert).has_value()) << "0 % at both its thresholds";
  // Table 1's levels stay the ends.
  EXPECT_DOUBLE_EQ(o.setup.cautionary.glove_vibration, 0.4);
  EXPECT_DOUBLE_EQ(o.setup.imminent.glove_vibration, 1.0);
  const HmiOptions acceptance = shipped("acceptance");
  EXPECT_DOUBLE_EQ(acceptance.setup.cautionary.throttle_haptic, 0.4);
  EXPECT_DOUBLE_EQ(acceptance.setup.imminent.throttle_haptic, 1.0);
}

TEST(HmiManager, ShippedEffectiveGloveIsHalfWayAtHalfTheCurveWarningsRange) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  m.on_warning(0.0, curve(WarningLevel::kCautionary, 50.0));
  m.update(0.0);
  EXPECT_DOUBLE_EQ(m.command().devices.glove_vibration, 0.7) << "0.4 + (1.0 - 0.4) / 2";
  EXPECT_EQ(m.command().devices.throttle_haptic, 0.0) << "0 at both ends";
}

TEST(HmiManager, CautionaryIntensitiesAreTheLowEndAtOrBelowTheRangesLow) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  double now = 0.0;
  for (const double risk : {0.0, 20.0, 39.9, 40.0}) {
    const DeviceAction d = devices_at(m, now += 0.1, WarningLevel::kCautionary, risk);
    EXPECT_DOUBLE_EQ(d.throttle_haptic, s.cautionary.throttle_haptic) << risk;
    EXPECT_DOUBLE_EQ(d.glove_vibration, s.cautionary.glove_vibration) << risk;
    EXPECT_DOUBLE_EQ(d.helmet_vibration, s.cautionary.helmet_vibration) << risk;
  }
}

TEST(HmiManager, CautionaryIntensitiesAreTheHighEndAtOrAboveTheRangesHigh) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  double now = 0.0;
  for (const double risk : {60.0, 60.1, 80.0, 100.0, 150.0}) {
    const DeviceAction d = devices_at(m, now += 0.1, WarningLevel::kCautionary, risk);
    EXPECT_DOUBLE_EQ(d.throttle_haptic, s.imminent.throttle_haptic) << risk;
    EXPECT_DOUBLE_EQ(d.glove_vibration, s.imminent.glove_vibration) << risk;
    EXPECT_DOUBLE_EQ(d.helmet_vibration, s.imminent.helmet_vibration) << risk;
    EXPECT_EQ(d.colour, Colour::kOrange) << "the colour and blink are the level's";
    EXPECT_FALSE(d.blink);
  }
}

TEST(HmiManager, CautionaryIntensitiesRiseLinearlyWithTheRiskInsideTheRange) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  const auto expected = [](double low, double high, double risk) {
    return low + (high - low) * (risk - 40.0) / 20.0;
  };
  double now = 0.0;
  DeviceAction before = devices_at(m, now, WarningLevel::kCautionary, 40.0);
  for (double risk = 41.0; risk < 60.0; risk += 1.0) {
    m.on_warning(now += 0.1, curve(WarningLevel::kCautionary, risk));
    m.on_warning(now, warning(ArasFunction::kSpeedAlert, WarningLevel::kNone));
    EXPECT_TRUE(m.update(now)) << "a changed intensity is a changed command, published at once";
    const DeviceAction& d = m.command().devices;
    EXPECT_NEAR(d.throttle_haptic,
                expected(s.cautionary.throttle_haptic, s.imminent.throttle_haptic, risk), 1e-12);
    EXPECT_NEAR(d.glove_vibration,
                expected(s.cautionary.glove_vibration, s.imminent.glove_vibration, risk), 1e-12);
    EXPECT_NEAR(d.helmet_vibration,
                expected(s.cautionary.helmet_vibration, s.imminent.helmet_vibration, risk), 1e-12);
    EXPECT_GT(d.throttle_haptic, before.throttle_haptic) << risk;
    EXPECT_GT(d.glove_vibration, before.glove_vibration) << risk;
    EXPECT_GT(d.helmet_vibration, before.helmet_vibration) << risk;
    before = d;
  }
}

TEST(HmiManager, ImminentDrivesTheImminentIntensitiesWhateverTheRisk) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  double now = 0.0;
  for (const double risk : {0.0, 50.0, 100.0}) {
    const DeviceAction d = devices_at(m, now += 0.1, WarningLevel::kImminent, risk);
    EXPECT_DOUBLE_EQ(d.throttle_haptic, s.imminent.throttle_haptic) << risk;
    EXPECT_DOUBLE_EQ(d.glove_vibration, s.imminent.glove_vibration) << risk;
    EXPECT_DOUBLE_EQ(d.helmet_vibration, s.imminent.helmet_vibration) << risk;
    EXPECT_EQ(d.colour, Colour::kRed);
    EXPECT_TRUE(d.blink);
  }
}

TEST(HmiManager, AFunctionWithoutARangeKeepsTheStepLevels) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  m.on_warning(0.0, curve(WarningLevel::kNone, 0.0));
  m.on_warning(0.0, {ArasFunction::kSpeedAlert, WarningLevel::kCautionary, 90.0, ""});
  m.update(0.0);
  ASSERT_EQ(m.command().function, ArasFunction::kSpeedAlert);
  EXPECT_DOUBLE_EQ(m.command().devices.throttle_haptic, s.cautionary.throttle_haptic);
  EXPECT_DOUBLE_EQ(m.command().devices.glove_vibration, s.cautionary.glove_vibration);
  EXPECT_DOUBLE_EQ(m.command().devices.helmet_vibration, s.cautionary.helmet_vibration);
}

TEST(HmiManager, ACautionaryHeldAfterItsFunctionDroppedIsAtTheLowEnd) {
  HmiManager m(every_device());
  const HmiSetup& s = m.options().setup;
  EXPECT_DOUBLE_EQ(devices_at(m, 0.0, WarningLevel::kCautionary, 55.0).glove_vibration, 0.75);
  // The function clears with its risk still high (nothing to slow down for): the icon is held,
  // the intensities go back to the level's own.
  const DeviceAction held = devices_at(m, 0.2, WarningLevel::kNone, 55.0);
  EXPECT_EQ(m.command().level, WarningLevel::kCautionary) << "held for min_display_time";
  EXPECT_DOUBLE_EQ(held.throttle_haptic, s.cautionary.throttle_haptic);
  EXPECT_DOUBLE_EQ(held.glove_vibration, s.cautionary.glove_vibration);
  EXPECT_DOUBLE_EQ(held.helmet_vibration, s.cautionary.helmet_vibration);
  EXPECT_EQ(held.colour, Colour::kOrange);
  // Back at CAUTIONARY: its risk drives again.
  EXPECT_DOUBLE_EQ(devices_at(m, 0.3, WarningLevel::kCautionary, 55.0).glove_vibration, 0.75);
  // Silent, so its last risk is stale: the held level's own intensities.
  m.on_warning(0.6, warning(ArasFunction::kSpeedAlert, WarningLevel::kNone));
  m.update(0.6);
  EXPECT_EQ(m.command().level, WarningLevel::kCautionary);
  EXPECT_EQ(m.command().unavailable, std::vector<ArasFunction>{ArasFunction::kCurveWarning});
  EXPECT_DOUBLE_EQ(m.command().devices.glove_vibration, s.cautionary.glove_vibration);
}

TEST(HmiManager, ARiskIndexThatIsNotANumberCountsAsTheLowEnd) {
  HmiManager m(every_device());
  const DeviceAction d =
      devices_at(m, 0.0, WarningLevel::kCautionary, std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(d.glove_vibration, m.options().setup.cautionary.glove_vibration);
}

TEST(HmiManager, ABadRiskRangeIsRefusedWithFileAndKey) {
  const auto with_risk = [](const std::string& risk) {
    return config_error(kEveryDevice + "functions: {curve_warning: {risk: " + risk + "}}\n");
  };
  const std::string key = "hmi.yaml: functions.curve_warning.risk";
  EXPECT_EQ(with_risk("{low: 40, high: 60}"), "");
  EXPECT_EQ(with_risk("{low: 60, high: 40}"), key + ".high: must be above low");
  EXPECT_EQ(with_risk("{low: 50, high: 50}"), key + ".high: must be above low");
  EXPECT_EQ(with_risk("{low: -1, high: 60}").rfind(key + ".low: ", 0), 0u);
  EXPECT_EQ(with_risk("{low: 40, high: 101}").rfind(key + ".high: ", 0), 0u);
  EXPECT_EQ(with_risk("{low: 40}").rfind(key + ".high: ", 0), 0u);
  EXPECT_EQ(with_risk("[37.5, 62.5]").rfind(key + ": ", 0), 0u);
  EXPECT_EQ(with_risk("{low: 40, high: 60, top: 80}"), key + ".top: unknown key");
  EXPECT_EQ(config_error(kEveryDevice + "functions: {curve_warning: {risks: {}}}\n"),
            "hmi.yaml: functions.curve_warning.risks: unknown key");
}

TEST(HmiManager, BadConfigurationIsNamed) {
  const auto bad = [](const std::string& yaml) {
    const auto config = runtime::ConfigNode::from_string(yaml, "hmi.yaml");
    return load_hmi_options(config, kDeadline);
  };
  const std::string base =
      "rate: 10\ncheck_rate: 100\nmin_display_time: 1\nsilent_after: 0.25\n"
      "setups: {off: {log_only: true}}\n";
  EXPECT_THROW(bad(base + "setup: off\nfunctions: {curve_warnin: {}}\n"), runtime::ConfigError);
  EXPECT_THROW(bad(base + "setup: loud\nfunctions: {}\n"), runtime::ConfigError);
  EXPECT_NO_THROW(bad(base + "setup: off\nfunctions: {curve_warning: {}}\n"));
}

TEST(HmiManager, ImminentBeatsCautionaryAndAtEqualLevelCollisionBeatsCurveBeatsSpeed) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kSpeedAlert, WarningLevel::kImminent));
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kCautionary));
  m.update(0.0);
  EXPECT_EQ(m.command().function, ArasFunction::kSpeedAlert);
  EXPECT_EQ(m.command().icon, Icon::kSpeedLimit);
  EXPECT_EQ(m.command().active, std::vector<ArasFunction>{ArasFunction::kCurveWarning});

  m.on_warning(0.1, warning(ArasFunction::kCurveWarning, WarningLevel::kImminent));
  m.update(0.1);
  EXPECT_EQ(m.command().function, ArasFunction::kCurveWarning) << "curve over speed at IMMINENT";
  EXPECT_EQ(m.command().active, std::vector<ArasFunction>{ArasFunction::kSpeedAlert});

  m.on_warning(0.2, warning(ArasFunction::kFrontalCollisionWarning, WarningLevel::kImminent));
  m.update(0.2);
  EXPECT_EQ(m.command().function, ArasFunction::kFrontalCollisionWarning);
  EXPECT_EQ(m.command().icon, Icon::kFrontalCollision);
  EXPECT_EQ(m.command().active,
            (std::vector<ArasFunction>{ArasFunction::kCurveWarning, ArasFunction::kSpeedAlert}));
}

TEST(HmiManager, AClearedWarningGoesAfterTheMinimumDisplayTimeNotBefore) {
  HmiManager m(shipped());
  const double min = m.options().min_display_time;
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kCautionary));
  m.update(0.0);
  all_quiet(m, 0.2);  // cleared at once by the function
  m.update(0.2);
  EXPECT_EQ(m.command().level, WarningLevel::kCautionary) << "held: no flicker";
  EXPECT_TRUE(m.command().active.empty());
  all_quiet(m, min - 0.01);
  m.update(min - 0.01);
  EXPECT_EQ(m.command().level, WarningLevel::kCautionary);
  all_quiet(m, min);
  EXPECT_TRUE(m.update(min));
  EXPECT_EQ(m.command().level, WarningLevel::kNone);

  // Shown for longer than the minimum: removed as soon as the function clears it.
  m.on_warning(2.0, warning(ArasFunction::kCurveWarning, WarningLevel::kCautionary));
  m.update(2.0);
  m.on_warning(2.0 + 2 * min, warning(ArasFunction::kCurveWarning, WarningLevel::kNone));
  EXPECT_TRUE(m.update(2.0 + 2 * min));
  EXPECT_EQ(m.command().level, WarningLevel::kNone);
}

TEST(HmiManager, ASilentFunctionIsUnavailableByNameAndTheCurveWarningsShowsItsIcon) {
  HmiManager m(shipped());
  m.update(0.0);
  EXPECT_EQ(m.command().level, WarningLevel::kUnavailable) << "nothing heard yet";
  EXPECT_EQ(m.command().unavailable.size(), 3u);
  EXPECT_EQ(m.command().reason, "curve_warning: not heard yet");

  all_quiet(m, 1.0);
  m.update(1.0);  // the unavailable icon has had its minimum time
  EXPECT_EQ(m.command().level, WarningLevel::kNone);
  for (double t = 2.6; t < 3.0; t += 0.1) {
    m.on_warning(t, warning(ArasFunction::kSpeedAlert, WarningLevel::kNone));
    m.on_warning(t, warning(ArasFunction::kFrontalCollisionWarning, WarningLevel::kNone));
  }
  // The curve warning last spoke at 1.0 s: silent past 1.25 s.
  m.update(3.0);
  const HmiCommand& c = m.command();
  EXPECT_EQ(c.level, WarningLevel::kUnavailable);
  EXPECT_EQ(c.function, ArasFunction::kCurveWarning);
  EXPECT_EQ(c.icon, Icon::kSystemUnavailable);
  EXPECT_EQ(c.unavailable, std::vector<ArasFunction>{ArasFunction::kCurveWarning});
  EXPECT_EQ(c.reason, "curve_warning: silent for 2.00 s");
}

TEST(HmiManager, ASpeedAlertUnavailableIsListedButShowsNoIcon) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kSpeedAlert, WarningLevel::kUnavailable, "no limit"));
  m.update(0.0);
  EXPECT_EQ(m.command().level, WarningLevel::kNone);
  EXPECT_EQ(m.command().icon, Icon::kOff);
  EXPECT_EQ(m.command().unavailable, std::vector<ArasFunction>{ArasFunction::kSpeedAlert});
}

TEST(HmiManager, AWarningBeatsTheUnavailableIcon) {
  HmiManager m(shipped());
  all_quiet(m, 0.0);
  m.on_warning(0.0, warning(ArasFunction::kCurveWarning, WarningLevel::kUnavailable, "no plan"));
  m.update(0.0);
  EXPECT_EQ(m.command().icon, Icon::kSystemUnavailable);
  m.on_warning(0.1, warning(ArasFunction::kSpeedAlert, WarningLevel::kCautionary));
  m.update(0.1);
  EXPECT_EQ(m.command().function, ArasFunction::kSpeedAlert);
  EXPECT_EQ(m.command().icon, Icon::kSpeedLimit);
  EXPECT_EQ(m.command().unavailable, std::vector<ArasFunction>{ArasFunction::kCurveWarning});
}

}  // namespace
}  // namespace aras::hmi
