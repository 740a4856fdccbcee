// The HMI manager's rules on the shipped configuration: arbitration by level then function,
// the setups of Table 1, the minimum display time, silence as unavailability by name.
#include "aras/hmi/hmi_manager.hpp"

#include <gtest/gtest.h>

#include <fstream>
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
  return {f, level, reason};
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
