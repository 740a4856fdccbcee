// The Fig. 7 calibration across the curves riders meet, 15-36 m/s and radii 30-200 m, with and
// without a 40 m entry clothoid. The initial jerk of the delayed-response preview warns when
// braking must begin a response time from now, so when the warning comes depends on how much
// slowing the curve asks for and how gently it begins (an entry clothoid lets the plan brake into
// it). Checked here: a rider 1.5 times too fast (from 20 m/s) is first warned 2.5-5.5 s before
// the curve's geometric start, any rider 30 % too fast at least 1 s before it, a rider at a speed
// the curve allows (95 % of its comfortable speed) or following the safe-optimal manoeuvre never.
// The times are printed; the README lists them. (In time by the evaluation's definitions, the
// last comfortable braking point: lead_time_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "approach.hpp"
#include "shipped_options.hpp"

namespace aras::cw {
namespace {

using testing::Curve;
using testing::Rider;
using testing::SyntheticRoad;

constexpr double kCurveCurvature = 0.002;  // road/road.yaml, ahead.curve_curvature [1/m]

struct Approach {
  double speed;       // held [m/s]
  double radius;      // of the arc [m]
  double transition;  // entry (and exit) clothoid, 0 none [m]
  // The plan rides the short arc across the lane's width (outside-inside-outside) at the held
  // speed, inside the envelope: no slowing asked, no warning, though the lane centre's
  // curvature is beyond it (36 m/s into 60 m of 200 m radius entered straight) [-].
  bool across_lane = false;
};

void PrintTo(const Approach& a, std::ostream* os) {
  *os << a.speed << " m/s, radius " << a.radius << " m, clothoid " << a.transition << " m";
}

// Where the road ahead says the curve begins, from the curve's start [m].
double curve_begins(const Approach& a) {
  return a.transition > 0.0 ? a.transition * kCurveCurvature * a.radius : 0.0;
}

struct Outcome {
  // Time to the curve's geometric start at the first warning, -1 none [s].
  double first_warning_time = -1.0;
  bool follower_warned = false;  // a rider following the preview was warned [-]
};

class Calibration : public ::testing::TestWithParam<Approach> {
 protected:
  Outcome ride(const Approach& a, Rider rider) {
    const double start = 7.0 * a.speed;  // 7 s before the curve: no case is warned earlier
    SyntheticRoad road;
    road.curves.push_back(Curve{start, a.radius, 60.0, a.transition});
    planner_.reset();
    CurveWarning warning(options_.warning, options_.rider.ax_brake_max);
    const auto steps =
        testing::ride(planner_, warning, road, 0.0, start + curve_begins(a), a.speed, 0.0, rider);
    Outcome out;
    for (const auto& step : steps) {
      const double to_curve = start + curve_begins(a) - step.s;
      // A rider riding straight into an arc too close to follow it even across the lane is past
      // planning (IMMINENT by then, and held): only there may a plan not converge.
      if (step.warning.level != WarningLevel::kImminent) {
        EXPECT_EQ(step.plan.status, PlanStatus::kOk)
            << to_curve << " m before the curve: " << step.plan.failure;
      }
      const bool warned = step.warning.level == WarningLevel::kCautionary ||
                          step.warning.level == WarningLevel::kImminent;
      if (!warned) continue;
      if (rider == Rider::kFollowsPreview) {
        ADD_FAILURE() << "preview follower warned " << to_curve << " m before the curve at "
                      << step.state.speed << " m/s: " << step.warning.reason;
        out.follower_warned = true;
      }
      if (out.first_warning_time < 0.0) out.first_warning_time = (start - step.s) / a.speed;
    }
    return out;
  }

  CwOptions options_ = testing::untimed_options();
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};
};

TEST_P(Calibration, TooFastIsWarnedInTimeAndThePreviewFollowerNever) {
  const Approach a = GetParam();
  const double comfortable = std::sqrt(options_.planner.envelope_use * 4.0 * a.radius);
  const Outcome holding = ride(a, Rider::kHoldsAcceleration);
  const Outcome following = ride(a, Rider::kFollowsPreview);
  std::printf("%4.0f m/s  R %4.0f m  clothoid %3.0f m  (comfortable %4.1f m/s): first warning %s",
              a.speed, a.radius, a.transition, comfortable,
              holding.first_warning_time < 0 ? "none" : "");
  if (holding.first_warning_time >= 0) {
    std::printf("%.2f s before the curve's start (%.2f s before |kappa| = %.3f)",
                holding.first_warning_time, holding.first_warning_time + curve_begins(a) / a.speed,
                kCurveCurvature);
  }
  std::printf(", preview follower %s\n", following.follower_warned ? "WARNED" : "not warned");
  EXPECT_FALSE(following.follower_warned);
  // The ride starts 7 s before the curve: a warning at the first plans would be a censored time.
  EXPECT_LT(holding.first_warning_time, 6.8);
  const double excess = a.speed / comfortable;
  if (excess <= 0.95 || a.across_lane) {
    EXPECT_LT(holding.first_warning_time, 0.0) << "a speed the road allows was warned";
  } else if (excess >= 1.5 && a.speed >= 20.0) {
    EXPECT_GE(holding.first_warning_time, 2.5);
    EXPECT_LE(holding.first_warning_time, 5.5);
  } else if (excess >= 1.3) {
    EXPECT_GE(holding.first_warning_time, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    SpeedsAndRadii, Calibration,
    ::testing::Values(Approach{15, 30, 0}, Approach{15, 30, 40}, Approach{22, 50, 0},
                      Approach{22, 50, 40}, Approach{25, 50, 0}, Approach{25, 50, 40},
                      Approach{29, 60, 0}, Approach{29, 60, 40}, Approach{29, 120, 0},
                      Approach{29, 120, 40}, Approach{36, 120, 0}, Approach{36, 120, 40},
                      Approach{36, 200, 0, true}, Approach{36, 200, 40}, Approach{22, 200, 0},
                      Approach{22, 200, 40}, Approach{15, 60, 0}, Approach{15, 60, 40}),
    [](const auto& param_info) {
      const Approach& a = param_info.param;
      return std::to_string(static_cast<int>(a.speed)) + "mps_R" +
             std::to_string(static_cast<int>(a.radius)) +
             (a.transition > 0.0 ? "_clothoid" : "_no_clothoid");
    });

}  // namespace
}  // namespace aras::cw
