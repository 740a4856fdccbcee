// The curve warning in time on every kind of curve entry, by the evaluation's definitions
// (components/eval/README.md, "Judged against the truth"): a rider holding its speed is first
// warned between the reaction time (1 s) and 5 s before the curve's last comfortable braking
// point (braking at 3 m/s^2 keeps u^2 |kappa| inside the envelope's lateral limit through the
// whole curve, clothoids included), in one onset that lasts until the curve is behind; a rider
// holding a speed the curve asks at most 0.8 of the envelope for is never warned; a rider
// accelerating towards a curve, judged at its speed at the onset, is warned in time too. The
// planner is the node's, planned every 0.1 s as the node plans; the leads are printed (the cw
// README's table is made of them).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "approach.hpp"
#include "aras/eval/evaluation.hpp"
#include "shipped_options.hpp"

namespace aras::cw {
namespace {

using testing::Curve;
using testing::Rider;
using testing::SyntheticRoad;

constexpr double kComfortableBraking = 3.0;  // config/eval/eval.yaml truth [m/s^2]
constexpr double kReactionTime = 1.0;        // [s]
constexpr double kMaxLead = 5.0;             // [s]
constexpr double kFalseAlarmUse = 0.8;       // [-]

struct Entry {
  const char* kind;           // what the test name says
  std::vector<Curve> curves;  // from 0 m, the first at kFirstCurve
  double speed;               // held, or at the start when accelerating [m/s]
  double accel = 0.0;         // held from the start [m/s^2]
};

void PrintTo(const Entry& e, std::ostream* os) { *os << e.kind << " at " << e.speed << " m/s"; }

constexpr double kFirstCurve = 400.0;  // where the first curve starts [m]

// The road's curvature every 0.25 m over its curves, for the braking point.
std::vector<eval::CurvePoint> curve_points(const SyntheticRoad& road) {
  std::vector<eval::CurvePoint> points;
  const Curve& last = road.curves.back();
  const double end = last.start + 2.0 * last.transition + last.arc_length;
  for (double s = road.curves.front().start; s <= end; s += 0.25)
    points.push_back({s, road.curvature(s)});
  return points;
}

struct Judged {
  double demand = 0.0;         // the curves' peak u^2 |kappa| / ay_max at the held speed [-]
  double braking_point = 0.0;  // [m], NaN none
  double lead = -1.0;          // first onset to the braking point [s], NaN none
  int onsets = 0;              // before the curves are behind [-]
};

class LeadTime : public ::testing::TestWithParam<Entry> {
 protected:
  Judged ride(const Entry& e) {
    SyntheticRoad road;
    road.curves = e.curves;
    const auto points = curve_points(road);
    // The curves' demand and last comfortable braking point for a rider at `u` [m/s] from `s0`
    // [m] on, holding that speed.
    const auto judge_at = [&](double u, double s0, Judged& j) {
      j.demand = 0.0;
      for (const auto& p : points)
        if (p.distance >= s0)
          j.demand = std::max(j.demand, u * u * std::abs(p.curvature) / ay_max());
      const auto point =
          eval::last_comfortable_braking_point(points, s0, u, ay_max(), kComfortableBraking);
      j.braking_point = point ? *point : std::nan("");
    };
    Judged out;
    judge_at(e.speed, 0.0, out);
    // From 8 s of travel before the braking point (or the first curve) to the curves' end; an
    // accelerating rider from 6 s before the first curve.
    const double from =
        e.accel != 0.0
            ? kFirstCurve - 6.0 * e.speed
            : std::max(0.0, (std::isnan(out.braking_point) ? kFirstCurve : out.braking_point) -
                                8.0 * e.speed);
    planner_.reset();
    CurveWarning warning(options_.warning, options_.rider.ax_brake_max);
    // An accelerating rider is followed to the first curve only: holding its acceleration into
    // the curve it soon rides past adherence, where no plan converges.
    const double until = e.accel != 0.0 ? kFirstCurve : points.back().distance;
    const auto steps = testing::ride(planner_, warning, road, from, until, e.speed, e.accel,
                                     Rider::kHoldsAcceleration);
    // An accelerating rider is judged at the speed it has where the curves begin, or at the
    // first onset: what it holds from there.
    if (e.accel != 0.0) {
      for (const auto& step : steps) {
        const bool warned = step.warning.level == WarningLevel::kCautionary ||
                            step.warning.level == WarningLevel::kImminent;
        if (warned || step.s >= kFirstCurve) {
          judge_at(step.state.speed, step.s, out);
          break;
        }
      }
    }
    bool raised = false;
    out.lead = std::nan("");
    for (const auto& step : steps) {
      const bool now = step.warning.level == WarningLevel::kCautionary ||
                       step.warning.level == WarningLevel::kImminent;
      if (now && !raised) {
        ++out.onsets;
        const double to = std::isnan(out.braking_point) ? kFirstCurve : out.braking_point;
        if (out.onsets == 1) out.lead = (to - step.s) / step.state.speed;
      }
      if (now != raised && std::getenv("ARAS_LEAD_DEBUG"))
        std::printf("  %s at s %.1f (%.1f m/s): %s\n", now ? "raised" : "cleared", step.s,
                    step.state.speed, step.warning.reason.c_str());
      raised = now;
    }
    return out;
  }

  double ay_max() const { return options_.rider.ay_max; }

  CwOptions options_ = testing::untimed_options();
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};
};

TEST_P(LeadTime, InTimeOnceOrNeverWhenTheCurveAsksLittle) {
  const Entry e = GetParam();
  const Judged j = ride(e);
  std::printf("%-34s %4.0f m/s  demand %4.2f  braking point %6.1f m: ", e.kind, e.speed, j.demand,
              j.braking_point);
  if (j.onsets == 0)
    std::printf("no warning\n");
  else
    std::printf("first warning %5.2f s before it, %d onset(s)\n", j.lead, j.onsets);
  if (j.demand <= kFalseAlarmUse) {
    EXPECT_EQ(j.onsets, 0) << "a false alarm";
    return;
  }
  if (j.demand <= 1.0) return;  // tolerated either way
  ASSERT_GE(j.onsets, 1) << "missed";
  EXPECT_GE(j.lead, kReactionTime) << "late";
  EXPECT_LE(j.lead, kMaxLead) << "early";
  EXPECT_EQ(j.onsets, 1) << "one warning, one onset";
}

// A curve of `radius` [m] at kFirstCurve with entry (and exit) clothoids of `transition` [m].
Curve curve(double radius, double transition, double arc = 80.0, double start = kFirstCurve) {
  return Curve{start, radius, arc, transition};
}

// An S-bend: `radius` left then right, each `transition` in and out, back to back.
std::vector<Curve> s_bend(double radius, double transition) {
  const double first = 2.0 * transition + 60.0;
  return {curve(radius, transition, 60.0), curve(-radius, transition, 60.0, kFirstCurve + first)};
}

INSTANTIATE_TEST_SUITE_P(
    KindsOfEntry, LeadTime,
    ::testing::Values(
        Entry{"straight into R 50 m", {curve(50, 0)}, 18},
        Entry{"straight into R 50 m", {curve(50, 0)}, 22},
        Entry{"30 m clothoid into R 40 m", {curve(40, 30)}, 16},
        Entry{"30 m clothoid into R 40 m", {curve(40, 30)}, 20},
        Entry{"40 m clothoid into R 50 m", {curve(50, 40)}, 18},
        Entry{"40 m clothoid into R 50 m", {curve(50, 40)}, 22},
        Entry{"80 m clothoid into R 120 m", {curve(120, 80)}, 27},
        Entry{"80 m clothoid into R 120 m", {curve(120, 80)}, 32},
        Entry{"S-bend R 90 m", s_bend(90, 20), 22}, Entry{"S-bend R 90 m", s_bend(90, 20), 25},
        Entry{
            "R 200 m then R 60 m", {curve(200, 30, 80), curve(60, 30, 60, kFirstCurve + 140)}, 20},
        Entry{
            "R 200 m then R 60 m", {curve(200, 30, 80), curve(60, 30, 60, kFirstCurve + 140)}, 24},
        Entry{"40 m clothoid into R 400 m", {curve(400, 40, 150)}, 38},
        Entry{"40 m clothoid into R 300 m", {curve(300, 40, 150)}, 40},
        Entry{"straight into R 120 m, little asked", {curve(120, 0)}, 16},
        Entry{"40 m clothoid into R 60 m, little asked", {curve(60, 40)}, 12},
        Entry{"straight into R 50 m, accelerating at 1 m/s^2", {curve(50, 0)}, 14, 1.0},
        Entry{"40 m clothoid into R 50 m, accelerating at 2 m/s^2", {curve(50, 40)}, 12, 2.0}),
    [](const auto& param_info) {
      std::string name = param_info.param.kind;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name + "_" + std::to_string(static_cast<int>(param_info.param.speed)) + "mps";
    });

}  // namespace
}  // namespace aras::cw
