#include "aras/topic/rate_meter.hpp"

#include <gtest/gtest.h>

namespace aras::topic {
namespace {

TEST(RateMeter, SteadyRate) {
  RateMeter meter(10);
  for (int i = 0; i < 50; ++i) meter.on_sample(static_cast<std::uint64_t>(i) * 10'000'000ULL);
  const RateStats stats = meter.stats();
  EXPECT_EQ(stats.intervals, 10u);
  EXPECT_NEAR(stats.rate, 100.0, 1e-9);
  EXPECT_NEAR(stats.std_period, 0.0, 1e-12);
  EXPECT_EQ(meter.samples(), 50u);
}

TEST(RateMeter, WindowForgetsOldIntervals) {
  RateMeter meter(4);
  std::uint64_t t = 0;
  for (int i = 0; i < 10; ++i) meter.on_sample(t += 100'000'000ULL);  // 10 Hz
  for (int i = 0; i < 4; ++i) meter.on_sample(t += 20'000'000ULL);    // then 50 Hz
  const RateStats stats = meter.stats();
  EXPECT_NEAR(stats.rate, 50.0, 1e-6);
  EXPECT_NEAR(stats.min_period, 0.02, 1e-12);
  EXPECT_NEAR(stats.max_period, 0.02, 1e-12);
}

TEST(RateMeter, NoIntervalsYet) {
  RateMeter meter(4);
  EXPECT_EQ(meter.stats().intervals, 0u);
  meter.on_sample(5);
  EXPECT_EQ(meter.stats().intervals, 0u);
  EXPECT_EQ(meter.stats().rate, 0.0);
}

}  // namespace
}  // namespace aras::topic
