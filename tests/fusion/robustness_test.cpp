// What the estimator does when a sensor misbehaves or the motorcycle stands still: a stationary
// start, a GNSS jump, a GNSS outage (dead reckoning, DEGRADED, then invalid), every sensor silent
// (the gateway gone); and whether its covariance can be trusted (the normalized estimation error
// squared).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "aras/road/geometry.hpp"
#include "ride_harness.hpp"

namespace aras::fusion {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

using test::scenario;
using test::shipped_options;

TEST(Robustness, StandingStillNeitherMovesNorTurnsAndWaitsForACourse) {
  // On its stand, leaning 5 degrees right: the rates are noise and a bias, the accelerometer sees
  // gravity in the rolled frame, the wheels are still, the fixes scatter, the course is noise.
  road::Header header;
  header.geo_reference = "+proj=tmerc +lat_0=45.4 +lon_0=11.9 +ellps=WGS84";
  const road::GeoProjection projection(header);
  Estimator estimator(shipped_options(), &projection);
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal;
  const double lean = 5.0 * kDegree, g = shipped_options().vehicle.g;
  for (int i = 0; i <= 6000; ++i) {  // 60 s
    const double t = i * 0.01;
    ImuSample imu;
    imu.time = t;
    imu.rate[0] = 0.003 * normal(random);
    imu.rate[1] = 0.003 * normal(random);
    imu.rate[2] = 0.002 + 0.003 * normal(random);  // a bias the standstill reveals
    imu.accel[0] = 0.05 * normal(random);
    imu.accel[1] = g * std::sin(lean) + 0.05 * normal(random);
    imu.accel[2] = g * std::cos(lean) + 0.05 * normal(random);
    estimator.imu(imu);
    if (i % 2 == 0) estimator.wheels({t, 0.0, 0.0, true, false, 0.0, 0.0});
    if (i % 10 == 0) {
      GnssSample fix;
      fix.time = t;
      double lat = 0.0, lon = 0.0;
      ASSERT_TRUE(projection.to_geodetic(0.5 * normal(random), 0.5 * normal(random), lat, lon));
      fix.latitude_deg = lat;
      fix.longitude_deg = lon;
      fix.speed = std::abs(0.05 * normal(random));
      fix.course = std::abs(normal(random));
      fix.horizontal_accuracy = 0.5;
      fix.valid = true;
      estimator.gnss(fix);
    }
    const Estimate& e = estimator.estimate();
    ASSERT_TRUE(std::isfinite(e.x) && std::isfinite(e.yaw) && std::isfinite(e.roll)) << t;
  }
  const Estimate& e = estimator.estimate();
  EXPECT_NEAR(e.speed, 0.0, 0.01);
  EXPECT_NEAR(e.yaw_rate, 0.0, 1e-3) << "the gyro's bias is not a turn";
  EXPECT_NEAR(estimator.state()[Estimator::kBiasZ], 0.002, 5e-4);
  EXPECT_NEAR(e.roll, lean, 0.5 * kDegree);
  EXPECT_LT(std::hypot(e.x, e.y), 0.5);
  EXPECT_FALSE(e.valid) << "no heading until it moves";
  EXPECT_EQ(e.reason, "heading unknown: no GNSS course at speed yet");
}

// Position error over a ride, with `tamper` changing the fixes.
struct Outcome {
  double max_position_error = 0.0;              // [m]
  double max_position_error_after = 0.0;        // from `after` on [m]
  std::vector<std::pair<double, Estimate>> at;  // the estimate at the times asked
};

Outcome ride_with(const std::string& name, const std::function<void(GnssSample&)>& tamper,
                  double after, const std::vector<double>& times, double until = 1e9,
                  FusionOptions options = shipped_options()) {
  Outcome o;
  std::size_t next = 0;
  test::ride(
      scenario(name), options,
      [&](const ridesim::Truth& t, const Estimator& estimator) {
        const Estimate& e = estimator.estimate();
        if (t.time < 3.0) return;
        const double error = std::hypot(e.x - t.x, e.y - t.y);
        o.max_position_error = std::max(o.max_position_error, error);
        if (t.time >= after)
          o.max_position_error_after = std::max(o.max_position_error_after, error);
        if (next < times.size() && t.time >= times[next] - 1e-9) o.at.push_back({times[next++], e});
      },
      until, tamper);
  return o;
}

TEST(Robustness, AGnssJumpOf30MetresIsRefused) {
  const auto jump = [](GnssSample& fix) {
    if (fix.time >= 10.0 && fix.time < 11.0) fix.latitude_deg += 30.0 / 111320.0;  // multipath
  };
  const Outcome o = ride_with("curves_comfortable", jump, 3.0, {}, 20.0);
  EXPECT_LT(o.max_position_error, 1.5) << "the jumped fixes never pulled the estimate";
}

TEST(Robustness, AGnssOutageDeadReckonsThenDegradesThenIsInvalid) {
  // 10 s without a fix, then fixes again: dead reckoning, DEGRADED after 2 s, back within 2 s.
  const auto outage = [](GnssSample& fix) {
    if (fix.time >= 20.0 && fix.time < 30.0) fix.valid = false;
  };
  const Outcome o = ride_with("curves_comfortable", outage, 32.0, {19.9, 22.5, 29.9, 32.0}, 40.0);
  ASSERT_EQ(o.at.size(), 4u);
  EXPECT_FALSE(o.at[0].second.degraded);
  EXPECT_TRUE(o.at[1].second.valid);
  EXPECT_TRUE(o.at[1].second.degraded);
  EXPECT_NE(o.at[1].second.reason.find("GNSS outage of 2."), std::string::npos)
      << o.at[1].second.reason;
  EXPECT_GT(o.at[2].second.position_std, 2.0 * o.at[0].second.position_std) << "it grows";
  EXPECT_FALSE(o.at[3].second.degraded);
  EXPECT_LT(o.max_position_error_after, 1.0) << "fixes again pull it back";
  std::printf("10 s outage: position error at most %.2f m (1 sigma grew %.2f -> %.2f m)\n",
              o.max_position_error, o.at[0].second.position_std, o.at[2].second.position_std);

  // Longer than invalid_after: no valid estimate.
  FusionOptions quick = shipped_options();
  quick.invalid_after = 5.0;
  const auto long_outage = [](GnssSample& fix) {
    if (fix.time >= 20.0) fix.valid = false;
  };
  const Outcome lost = ride_with("curves_comfortable", long_outage, 1e9, {26.0}, 26.5, quick);
  ASSERT_EQ(lost.at.size(), 1u);
  EXPECT_FALSE(lost.at[0].second.valid);
  EXPECT_EQ(lost.at[0].second.reason.rfind("GNSS outage of 6 s: position no longer known", 0), 0u)
      << lost.at[0].second.reason;
}

TEST(Robustness, EverySensorSilentIsRecoveredFrom) {
  // The gateway restarted, the bus unplugged: no sample at all for a while, anywhere on a ride.
  // 2 s after the sensors are back the estimate must be on the road again, and stay so; carried
  // across 3 s it was up to 150 m off, refusing every fix after.
  int rides = 0;
  for (const char* name : {"demo", "curves_comfortable"}) {
    for (double start = 6.0; start < 24.0; start += 4.0) {  // the demo ends at 35-37 s
      for (double length : {0.5, 3.0, 6.0, 9.0}) {
        double worst_position = 0.0, worst_yaw = 0.0, valid_again = 1e9;
        std::string why_not;
        test::ride(
            scenario(name), shipped_options(),
            [&](const ridesim::Truth& t, const Estimator& estimator) {
              const Estimate& e = estimator.estimate();
              if (t.time >= start + length && e.valid && valid_again > 1e8) valid_again = t.time;
              if (t.time < start + length + 2.0) return;
              worst_position = std::max(worst_position, std::hypot(e.x - t.x, e.y - t.y));
              worst_yaw = std::max(worst_yaw, std::abs(road::wrap_angle(e.yaw - t.yaw)));
              if ((!e.valid || e.degraded) && why_not.empty()) why_not = e.reason;
            },
            start + length + 8.0, nullptr,
            [&](double time) { return time >= start && time < start + length; });
        const std::string ride = std::string(name) + ", silent " + std::to_string(length) +
                                 " s from " + std::to_string(start) + " s";
        EXPECT_LT(worst_position, 1.5) << ride;
        EXPECT_LT(worst_yaw, 0.1) << ride;
        EXPECT_EQ(why_not, "") << ride;
        EXPECT_LT(valid_again - (start + length), 0.5) << ride;
        ++rides;
      }
    }
  }
  EXPECT_EQ(rides, 2 * 5 * 4);
}

TEST(Robustness, AfterTheSensorsWereSilentItSaysItStartedAgain) {
  Estimator estimator(shipped_options(), nullptr);
  ImuSample imu;
  imu.accel[2] = 9.81;
  for (int i = 0; i <= 100; ++i) {
    imu.time = 0.01 * i;
    estimator.imu(imu);
  }
  EXPECT_EQ(estimator.estimate().reason, "no GNSS fix yet");
  imu.time += 5.0;  // no sample of any sensor for 5 s
  estimator.imu(imu);
  EXPECT_FALSE(estimator.estimate().valid);
  EXPECT_EQ(estimator.estimate().reason,
            "started again after 5.0 s without a sensor: no GNSS fix yet");
  imu.time += 0.01;
  estimator.imu(imu);
  EXPECT_EQ(estimator.estimate().time, imu.time) << "it runs on from there";
}

TEST(Robustness, TheCovarianceIsConsistentWithTheErrors) {
  // Normalized estimation error squared of roll, roll rate, speed and yaw rate, one sample a
  // second (the errors of neighbouring samples are not independent): its mean lies in the 95 %
  // chi-square band of 4 degrees of freedom over that many samples.
  double sum = 0.0;
  int count = 0;
  test::ride(scenario("curves_comfortable"), shipped_options(),
             [&](const ridesim::Truth& t, const Estimator& estimator) {
               if (t.time < 5.0 || std::abs(std::remainder(t.time, 1.0)) > 1e-6) return;
               const int index[4] = {Estimator::kRoll, Estimator::kRollRate, Estimator::kSpeed,
                                     Estimator::kYawRate};
               const double truth[4] = {t.roll, t.roll_rate, t.speed, t.yaw_rate};
               Eigen::Vector4d e;
               Eigen::Matrix4d p;
               for (int i = 0; i < 4; ++i) {
                 e[i] = estimator.state()[index[i]] - truth[i];
                 for (int j = 0; j < 4; ++j) p(i, j) = estimator.covariance()(index[i], index[j]);
               }
               sum += e.dot(p.ldlt().solve(e));
               ++count;
             });
  ASSERT_GT(count, 30);
  const double mean = sum / count;
  // 4 N degrees of freedom: mean 4, 95 % band 4 +- 1.96 sqrt(8 / N).
  const double half_width = 1.96 * std::sqrt(8.0 / count);
  std::printf("NEES mean %.2f over %d samples (band %.2f .. %.2f)\n", mean, count, 4.0 - half_width,
              4.0 + half_width);
  EXPECT_GT(mean, 4.0 - half_width);
  EXPECT_LT(mean, 4.0 + half_width);
}

}  // namespace
}  // namespace aras::fusion
