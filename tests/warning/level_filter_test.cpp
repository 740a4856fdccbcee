// The warning-level filter on hand-made sequences of measures, for a measure that falls with risk
// (a jerk, as the curve warning's) and one that rises (an overspeed, as a speed alert's).
#include "aras/warning/level_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace aras::warning {
namespace {

using L = WarningLevel;

// Falls with risk: CAUTIONARY at <= -3, IMMINENT at <= -5, as the curve warning ships.
LevelFilterOptions falling() {
  LevelFilterOptions o;
  o.cautionary = -3.0;
  o.imminent = -5.0;
  o.hysteresis = 1.0;
  o.hold_time = 0.5;
  o.unavailable_after = 1.0;
  return o;
}

// Rises with risk: CAUTIONARY from 2 m/s over the limit, IMMINENT from 5 m/s.
LevelFilterOptions rising() {
  LevelFilterOptions o;
  o.cautionary = 2.0;
  o.imminent = 5.0;
  o.hysteresis = 0.5;
  o.hold_time = 0.0;
  o.unavailable_after = 0.3;
  return o;
}

TEST(LevelFilter, ClassifiesAtTheThresholdsInTheDirectionOfRisk) {
  const LevelFilter down(falling());
  EXPECT_EQ(down.classify(-2.99, L::kNone), L::kNone);
  EXPECT_EQ(down.classify(-3.0, L::kNone), L::kCautionary) << "the threshold itself warns";
  EXPECT_EQ(down.classify(-5.0, L::kNone), L::kImminent);
  EXPECT_EQ(down.classify(-40.0, L::kNone), L::kImminent);
  const LevelFilter up(rising());
  EXPECT_EQ(up.classify(1.9, L::kNone), L::kNone);
  EXPECT_EQ(up.classify(2.0, L::kNone), L::kCautionary);
  EXPECT_EQ(up.classify(5.0, L::kNone), L::kImminent);
  EXPECT_EQ(up.classify(-3.0, L::kNone), L::kNone) << "below the limit is no risk";
}

TEST(LevelFilter, ALevelClearsOnlyPastTheHysteresisBand) {
  const LevelFilter down(falling());
  EXPECT_EQ(down.classify(-2.5, L::kCautionary), L::kCautionary);
  EXPECT_EQ(down.classify(-2.0, L::kCautionary), L::kNone) << "exactly past the band";
  EXPECT_EQ(down.classify(-4.5, L::kImminent), L::kImminent);
  EXPECT_EQ(down.classify(-3.5, L::kImminent), L::kCautionary);
  EXPECT_EQ(down.classify(-4.5, L::kUnavailable), L::kCautionary) << "UNAVAILABLE holds nothing";
  const LevelFilter up(rising());
  EXPECT_EQ(up.classify(1.6, L::kCautionary), L::kCautionary);
  EXPECT_EQ(up.classify(1.5, L::kCautionary), L::kNone);
  EXPECT_EQ(up.classify(4.6, L::kImminent), L::kImminent);
}

TEST(LevelFilter, RisesOneLevelPerStepAndHoldsARaisedLevel) {
  LevelFilter filter(falling());
  EXPECT_EQ(filter.update(0.0, L::kImminent, false), L::kCautionary) << "CAUTIONARY first";
  EXPECT_EQ(filter.update(0.1, L::kImminent, false), L::kImminent);
  EXPECT_EQ(filter.update(0.2, L::kNone, false), L::kImminent) << "raised 0.1 s ago";
  EXPECT_EQ(filter.update(0.59, L::kNone, false), L::kImminent);
  EXPECT_EQ(filter.update(0.7, L::kNone, false), L::kNone) << "hold time over: may drop";
}

TEST(LevelFilter, ADegradedAssessmentRaisesButNeverLowers) {
  LevelFilter filter(rising());
  EXPECT_EQ(filter.update(0.0, L::kCautionary, false), L::kCautionary);
  EXPECT_EQ(filter.update(1.0, L::kNone, true), L::kCautionary);
  EXPECT_EQ(filter.update(2.0, L::kImminent, true), L::kImminent);
  EXPECT_EQ(filter.update(3.0, L::kNone, false), L::kNone);
}

TEST(LevelFilter, FailuresHoldTheLevelThenMakeItUnavailable) {
  LevelFilter filter(falling());
  filter.update(0.0, L::kCautionary, false);
  EXPECT_FALSE(filter.fail(0.1));
  EXPECT_EQ(filter.level(), L::kCautionary) << "a failure must not clear a warning";
  EXPECT_FALSE(filter.fail(1.09));
  EXPECT_NEAR(filter.failing_for(1.09), 0.99, 1e-12);
  EXPECT_TRUE(filter.fail(1.2));
  EXPECT_EQ(filter.level(), L::kUnavailable);
  EXPECT_TRUE(filter.fail(1.5)) << "and stays so while the failures go on";
  EXPECT_EQ(filter.update(1.6, L::kImminent, false), L::kCautionary)
      << "back from UNAVAILABLE, rising from NONE";
  EXPECT_DOUBLE_EQ(filter.failing_for(1.6), 0.0);
  EXPECT_FALSE(filter.fail(1.7)) << "a new run of failures starts";
}

TEST(LevelFilter, UnavailableUntilTheNextAssessment) {
  LevelFilter filter(falling());
  filter.update(0.0, L::kCautionary, false);
  filter.set_unavailable();
  EXPECT_EQ(filter.level(), L::kUnavailable);
  EXPECT_EQ(filter.update(0.1, L::kNone, false), L::kNone) << "nothing to hold";
}

TEST(LevelFilter, RefusesOptionsOutsideTheirRanges) {
  EXPECT_THROW(LevelFilter(LevelFilterOptions{}), std::invalid_argument) << "equal thresholds";
  auto with = [](auto change) {
    LevelFilterOptions o = falling();
    change(o);
    return o;
  };
  EXPECT_THROW(LevelFilter(with([](auto& o) { o.hysteresis = -0.1; })), std::invalid_argument);
  EXPECT_THROW(LevelFilter(with([](auto& o) { o.hold_time = -1.0; })), std::invalid_argument);
  EXPECT_THROW(LevelFilter(with([](auto& o) { o.unavailable_after = -1.0; })),
               std::invalid_argument);
  EXPECT_THROW(LevelFilter(with([](auto& o) { o.imminent = std::nan(""); })),
               std::invalid_argument);
  LevelFilter filter(falling());
  EXPECT_THROW(filter.update(0.0, L::kUnavailable, false), std::invalid_argument);
  EXPECT_STREQ(to_string(L::kImminent), "imminent");
}

}  // namespace
}  // namespace aras::warning
