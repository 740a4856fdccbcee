// Properties of every returned preview manoeuvre: it satisfies its own dynamics, the friction
// ellipse, the envelope and the lane; it ends in steady motion; its shape is the paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "aras/cw/curve_warning.hpp"
#include "aras/cw/preview_planner.hpp"
#include "shipped_options.hpp"
#include "synthetic_road.hpp"

namespace aras::cw {
namespace {

using testing::Curve;
using testing::SyntheticRoad;
// The re-integration below runs the vehicle model itself, not the NLP's transcription of it.
using vehicle::kAccel;
using vehicle::kHeading;
using vehicle::kJerk;
using vehicle::kModelVariables;
using vehicle::kNodeStates;
using vehicle::kOffset;
using vehicle::kRoll;
using vehicle::kRollRate;
using vehicle::kSpeed;
using vehicle::kYawAccel;
using vehicle::kYawJerk;
using vehicle::kYawRate;
using vehicle::VehicleParameters;

// Every test runs with each solver: Ipopt, and the structured interior point, which must solve
// on its own (its plans are not Ipopt's fallback).
class Planner : public ::testing::TestWithParam<OcpSolverKind> {
 protected:
  // The paper's preview, acting at once: these tests judge the OCP and its solvers; the
  // delayed response has its own (ResponseTimeKeepsThePresentAcceleration).
  static CwOptions with_solver(OcpSolverKind solver) {
    CwOptions options = testing::untimed_options();
    options.planner.solver = solver;
    options.planner.response_time = 0.0;
    return options;
  }
  // A converged plan of the solver under test.
  static void expect_own(const PreviewManoeuvre& plan) {
    EXPECT_STREQ(plan.solved_by, GetParam() == OcpSolverKind::kFast ? "fast" : "ipopt");
  }

  CwOptions options_ = with_solver(GetParam());
  PreviewPlanner planner_{options_.planner, options_.vehicle, options_.rider, options_.friction};

  static VehicleState cruising(double speed, double accel = 0.0) {
    VehicleState state;
    state.speed = speed;
    state.accel_x = accel;
    return state;
  }
};

// x(s) of the plan's node variables between nodes k and k+1 by RK4 on the space-domain model with
// inputs and curvature linear in s, as the collocation assumes.
std::array<double, kNodeStates> integrate_interval(const VehicleParameters& vehicle,
                                                   const PreviewManoeuvre& p, std::size_t k) {
  auto node = [&](std::size_t i) {
    std::array<double, kModelVariables> z{};
    z[kRollRate] = p.omega_phi[i], z[kRoll] = p.phi[i], z[kYawRate] = p.omega_psi[i];
    z[kYawAccel] = p.a_psi[i], z[kSpeed] = p.u[i], z[kAccel] = p.a_x[i];
    z[kOffset] = p.n[i], z[kHeading] = p.alpha[i], z[kJerk] = p.j_x[i], z[kYawJerk] = p.j_psi[i];
    return z;
  };
  const auto z0 = node(k);
  const auto z1 = node(k + 1);
  const double length = p.s[k + 1] - p.s[k];
  const int substeps = 20;
  const double h = length / substeps;
  std::array<double, kNodeStates> x{};
  std::copy_n(z0.begin(), kNodeStates, x.begin());
  auto derivative = [&](const std::array<double, kNodeStates>& state, double f) {
    std::array<double, kModelVariables> z{};
    std::copy_n(state.begin(), kNodeStates, z.begin());
    z[kJerk] = z0[kJerk] + f * (z1[kJerk] - z0[kJerk]);
    z[kYawJerk] = z0[kYawJerk] + f * (z1[kYawJerk] - z0[kYawJerk]);
    const double kappa = p.kappa[k] + f * (p.kappa[k + 1] - p.kappa[k]);
    std::array<double, kNodeStates> dx{};
    space_dynamics(vehicle, z.data(), kappa, dx.data());
    return dx;
  };
  for (int i = 0; i < substeps; ++i) {
    const double f = static_cast<double>(i) / substeps;
    const double df = 1.0 / substeps;
    auto add = [](std::array<double, kNodeStates> a, const std::array<double, kNodeStates>& b,
                  double scale) {
      for (int j = 0; j < kNodeStates; ++j) a[j] += scale * b[j];
      return a;
    };
    const auto k1 = derivative(x, f);
    const auto k2 = derivative(add(x, k1, h / 2), f + df / 2);
    const auto k3 = derivative(add(x, k2, h / 2), f + df / 2);
    const auto k4 = derivative(add(x, k3, h), f + df);
    for (int j = 0; j < kNodeStates; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return x;
}

void expect_plan_is_consistent(const PreviewManoeuvre& p, const CwOptions& o) {
  ASSERT_EQ(p.status, PlanStatus::kOk);
  EXPECT_STREQ(p.solved_by, o.planner.solver == OcpSolverKind::kFast ? "fast" : "ipopt");
  ASSERT_GE(p.size(), 101u);
  const double margin = o.planner.lane_margin;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double a_y = p.u[k] * p.omega_psi[k];
    const double ellipse =
        std::pow(p.a_x[k] / o.friction.ax_max, 2) + std::pow(a_y / o.friction.ay_max, 2);
    EXPECT_LE(ellipse, 1.0 + 1e-6) << "friction ellipse at node " << k;
    EXPECT_LE(envelope_use(o.rider, p.a_x[k], a_y), 1.0 + 1e-3) << "envelope at node " << k;
    EXPECT_LE(p.n[k], p.b_left[k] - margin + 1e-6) << "left lane limit at node " << k;
    EXPECT_GE(p.n[k], p.b_right[k] + margin - 1e-6) << "right lane limit at node " << k;
  }
  // Each interval: re-integrating the plan's inputs from its node reaches the next node. The
  // roll mode is unstable (time constant ~0.3 s), so this is checked interval by interval. The
  // trapezoid's error per metre grows with the square of the step: the tolerances below hold
  // per metre at a 1.5 m step and grow as the step squared.
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const auto x = integrate_interval(o.vehicle, p, k);
    const double step = p.s[k + 1] - p.s[k];
    const double ds = step * std::max(1.0, step * step / (1.5 * 1.5));
    EXPECT_NEAR(x[kSpeed], p.u[k + 1], 2e-3 * ds) << "speed, interval " << k;
    EXPECT_NEAR(x[kAccel], p.a_x[k + 1], 2e-3 * ds) << "a_x, interval " << k;
    EXPECT_NEAR(x[kYawRate], p.omega_psi[k + 1], 4e-4 * ds) << "yaw rate, interval " << k;
    EXPECT_NEAR(x[kRoll], p.phi[k + 1], 2e-3 * ds) << "roll, interval " << k;
    EXPECT_NEAR(x[kRollRate], p.omega_phi[k + 1], 1e-2 * ds) << "roll rate, interval " << k;
    EXPECT_NEAR(x[kOffset], p.n[k + 1], 2e-3 * ds) << "offset, interval " << k;
    EXPECT_NEAR(x[kHeading], p.alpha[k + 1], 2e-4 * ds) << "heading, interval " << k;
  }
  // The time axis is the integral of dt/ds = (1 - n kappa) / (u cos alpha).
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const double rate =
        0.5 * ((1.0 - p.n[k] * p.kappa[k]) / (p.u[k] * std::cos(p.alpha[k])) +
               (1.0 - p.n[k + 1] * p.kappa[k + 1]) / (p.u[k + 1] * std::cos(p.alpha[k + 1])));
    EXPECT_NEAR(p.t[k + 1] - p.t[k], rate * (p.s[k + 1] - p.s[k]), 1e-9);
  }
  // Eq. 11: steady motion at the lane centre at the horizon's end, on the road's curvature there:
  // the yaw rate it asks for at that speed, the roll that balances it.
  const std::size_t last = p.size() - 1;
  EXPECT_NEAR(p.omega_phi[last], 0.0, 1e-6);
  EXPECT_NEAR(p.omega_psi[last], p.u[last] * p.kappa[last], 1e-6);
  EXPECT_NEAR(p.phi[last], vehicle::steady_turn_roll(o.vehicle, p.u[last], p.omega_psi[last]),
              1e-4);
  EXPECT_NEAR(p.a_x[last], 0.0, 1e-6);
  EXPECT_NEAR(p.n[last], 0.0, 1e-6);
  EXPECT_NEAR(p.alpha[last], 0.0, 1e-6);
}

TEST_P(Planner, PlanSatisfiesDynamicsFrictionEnvelopeAndLane) {
  SyntheticRoad road;
  road.curves.push_back(Curve{60.0, 60.0, 80.0, 25.0});
  road.curves.push_back(Curve{230.0, -40.0, 40.0, 20.0});
  const auto& plan = planner_.plan(cruising(22.0), road.ahead(0.0));
  expect_plan_is_consistent(plan, options_);
  EXPECT_DOUBLE_EQ(plan.s.front(), 0.0);
  // The horizon: 250 m (8 s is less), but no step longer than 0.1 s of travel.
  EXPECT_NEAR(plan.s.back(), 0.1 * 22.0 * (options_.planner.nodes - 1), 1e-9);
  EXPECT_DOUBLE_EQ(plan.u.front(), 22.0);
  // Warm-started plans further on are just as consistent.
  for (const double s : {10.0, 20.0, 40.0}) {
    expect_plan_is_consistent(planner_.plan(cruising(21.0, -1.0), road.ahead(s)), options_);
  }
}

// The delayed-response preview: for its first response_time the plan keeps the present
// acceleration (no jerk), then plans as the paper's does; a braking rider's hold stops at a
// quarter of its stopping distance.
TEST_P(Planner, ResponseTimeKeepsThePresentAcceleration) {
  options_.planner.response_time = 1.0;
  PreviewPlanner planner{options_.planner, options_.vehicle, options_.rider, options_.friction};
  SyntheticRoad road;
  road.curves.push_back(Curve{150.0, 60.0, 80.0, 25.0});
  for (const double accel : {0.5, 0.0, -1.0}) {
    planner.reset();
    const auto& plan = planner.plan(cruising(22.0, accel), road.ahead(0.0));
    ASSERT_EQ(plan.status, PlanStatus::kOk) << accel;
    expect_own(plan);
    EXPECT_NEAR(plan.response_time, 1.0, 0.01) << accel;
    const double hold = 22.0 + 0.5 * accel;  // travelled in 1 s [m]
    for (std::size_t k = 0; k < plan.size() && plan.s[k] < hold - 1e-6; ++k) {
      EXPECT_EQ(plan.j_x[k], 0.0) << "node " << k << ", a_x " << accel;
      EXPECT_NEAR(plan.a_x[k], accel, 1e-6) << "node " << k;
    }
    EXPECT_LT(plan.u.back(), 22.0) << "and then it slows for the curve";
  }
  planner.reset();
  const auto& braking = planner.plan(cruising(6.0, -4.0), road.ahead(0.0));
  ASSERT_EQ(braking.status, PlanStatus::kOk);
  // A quarter of the 4.5 m stop: 1.125 m, 0.2 s, where 1 s of braking would reach 2 m/s.
  EXPECT_NEAR(braking.response_time, 0.2, 0.02);
  EXPECT_GT(braking.u.back(), 1.0);
}

TEST_P(Planner, ApexSpeedIsTheComfortableCorneringSpeed) {
  SyntheticRoad road;
  const double radius = 60.0;
  road.curves.push_back(Curve{40.0, radius, 200.0, 20.0});
  const auto& plan = planner_.plan(cruising(14.0), road.ahead(0.0));
  ASSERT_EQ(plan.status, PlanStatus::kOk);
  expect_own(plan);
  // Speed and lateral acceleration 60 m into the arc.
  std::size_t mid = 0;
  while (plan.s[mid] < 120.0) ++mid;
  const double comfortable = std::sqrt(options_.rider.ay_max * radius);
  EXPECT_GT(plan.u[mid], 0.9 * comfortable);
  EXPECT_LT(plan.u[mid], 1.05 * comfortable);
  EXPECT_LE(plan.u[mid] * plan.omega_psi[mid], options_.rider.ay_max + 1e-3);
  // ISO 8855 on the left arc: yaw rate positive, roll negative (leaning left).
  EXPECT_GT(plan.omega_psi[mid], 0.0);
  EXPECT_LT(plan.phi[mid], -0.3);
}

// (d) of the warning behaviours, Fig. 6: with a positive initial a_x before a curve the preview
// speed first rises, reaches its minimum inside the curve and rises again at the exit.
TEST_P(Planner, PositiveInitialAccelerationGivesThePapersSpeedShape) {
  SyntheticRoad road;
  const Curve curve{60.0, 30.0, 30.0, 15.0};
  road.curves.push_back(curve);
  const auto& plan = planner_.plan(cruising(16.0, 1.5), road.ahead(0.0));
  ASSERT_EQ(plan.status, PlanStatus::kOk);
  expect_own(plan);
  EXPECT_GT(plan.u[3], plan.u[0]) << "speed first rises";
  const auto lowest = std::min_element(plan.u.begin(), plan.u.end()) - plan.u.begin();
  const double s_min = plan.s[static_cast<std::size_t>(lowest)];
  EXPECT_GE(s_min, curve.start) << "minimum before the curve";
  EXPECT_LE(s_min, curve.start + 2 * curve.transition + curve.arc_length) << "minimum after it";
  EXPECT_GT(plan.u.back(), plan.u[static_cast<std::size_t>(lowest)] + 0.5) << "rises at the exit";
}

TEST_P(Planner, OvertimeGivesTheLastPlanShiftedAndDegraded) {
  SyntheticRoad road;
  road.curves.push_back(Curve{120.0, 50.0, 40.0, 20.0});
  const PreviewManoeuvre first = planner_.plan(cruising(20.0), road.ahead(0.0));
  ASSERT_EQ(first.status, PlanStatus::kOk);
  std::size_t at_10m = 0;
  while (first.s[at_10m] < 10.0 - 1e-9) ++at_10m;

  planner_.set_max_solve_time(1e-7);
  const auto& degraded = planner_.plan(cruising(20.0), road.ahead(10.0));
  EXPECT_EQ(degraded.status, PlanStatus::kDegraded);
  EXPECT_DOUBLE_EQ(degraded.s.front(), 10.0);
  const double f = (10.0 - first.s[at_10m - 1]) / (first.s[at_10m] - first.s[at_10m - 1]);
  EXPECT_NEAR(degraded.u.front(), first.u[at_10m - 1] + f * (first.u[at_10m] - first.u[at_10m - 1]),
              1e-9);
  EXPECT_LT(degraded.solve_time, 0.05) << "the cap bounds the solve";

  PlannerOptions hurried = options_.planner;
  hurried.max_cold_solve_time = 1e-7;
  PreviewPlanner fresh(hurried, options_.vehicle, options_.rider, options_.friction);
  EXPECT_EQ(fresh.plan(cruising(20.0), road.ahead(0.0)).status, PlanStatus::kFailed)
      << "no previous plan to fall back on";
}

TEST_P(Planner, WarmStartNeedsFewerIterationsThanACold) {
  SyntheticRoad road;
  road.curves.push_back(Curve{150.0, 50.0, 40.0, 20.0});
  ASSERT_EQ(planner_.plan(cruising(20.0), road.ahead(0.0)).status, PlanStatus::kOk);
  const int warm = planner_.plan(cruising(20.0), road.ahead(2.0)).iterations;
  planner_.reset();
  const int cold = planner_.plan(cruising(20.0), road.ahead(2.0)).iterations;
  EXPECT_LT(warm, cold);
}

// A road ahead matched 10 m back (an older state) plans like one matched where the vehicle is.
TEST_P(Planner, RoadAheadOffsetSkipsTheDistanceAlreadyRidden) {
  SyntheticRoad road;
  road.curves.push_back(Curve{100.0, 50.0, 40.0, 20.0});
  RoadAhead late = road.ahead(40.0);
  late.offset = 10.0;
  const PreviewManoeuvre from_late = planner_.plan(cruising(20.0), late);
  planner_.reset();
  const PreviewManoeuvre from_here = planner_.plan(cruising(20.0), road.ahead(50.0));
  ASSERT_EQ(from_late.status, PlanStatus::kOk);
  ASSERT_EQ(from_here.status, PlanStatus::kOk);
  ASSERT_EQ(from_late.size(), from_here.size());
  for (std::size_t i = 0; i < from_late.size(); i += 10) {
    EXPECT_NEAR(from_late.kappa[i], from_here.kappa[i], 1e-12) << i;
    EXPECT_NEAR(from_late.u[i], from_here.u[i], 0.05) << i;
  }
}

TEST_P(Planner, TooShortARoadAheadFails) {
  SyntheticRoad road;
  EXPECT_EQ(planner_.plan(cruising(20.0), road.ahead(0.0, 30.0)).status, PlanStatus::kFailed);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Planner,
                         ::testing::Values(OcpSolverKind::kIpopt, OcpSolverKind::kFast),
                         [](const ::testing::TestParamInfo<OcpSolverKind>& solver) {
                           return solver.param == OcpSolverKind::kFast ? "Fast" : "Ipopt";
                         });

// A planner with `solver` and the Ipopt planner it is judged against, both untimed.
struct AgainstIpopt {
  explicit AgainstIpopt(OcpSolverKind solver)
      : options(with_solver(testing::untimed_options(), OcpSolverKind::kIpopt)),
        tested(with_solver(options, solver)),
        reference(options.planner, options.vehicle, options.rider, options.friction),
        planner(tested.planner, tested.vehicle, tested.rider, tested.friction) {}
  static CwOptions with_solver(CwOptions o, OcpSolverKind solver) {
    o.planner.solver = solver;
    return o;
  }
  CwOptions options, tested;
  PreviewPlanner reference, planner;
};

// The benchmark's approach: a 50 m radius curve at s = 300 m.
SyntheticRoad benchmark_approach() {
  SyntheticRoad road;
  road.curves.push_back(Curve{300.0, 50.0, 60.0, 20.0});
  return road;
}

// Each cycle's warning level is Ipopt's, or differs from it only at a threshold crossing of
// Ipopt's, for one cycle.
void expect_levels_as_ipopts(const std::vector<WarningLevel>& levels,
                             const std::vector<WarningLevel>& expected) {
  ASSERT_EQ(levels.size(), expected.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (levels[k] == expected[k]) continue;
    const bool at_crossing = (k > 0 && expected[k - 1] != expected[k]) ||
                             (k + 1 < expected.size() && expected[k + 1] != expected[k]);
    const bool one_cycle = (k > 0 && levels[k - 1] == expected[k - 1]) &&
                           (k + 1 == levels.size() || levels[k + 1] == expected[k + 1]);
    EXPECT_TRUE(at_crossing && one_cycle)
        << "cycle " << k << ": " << to_string(levels[k]) << ", Ipopt's " << to_string(expected[k]);
  }
}

// The structured interior point and Ipopt, each warm-started along an approach at 25 m/s to a
// 50 m curve at 10 Hz (the benchmark's, 300 m to 30 m before it): the same optimum, plan after
// plan, and the same warnings.
TEST(Solvers, FastReachesIpoptsOptimumAlongAnApproach) {
  AgainstIpopt solvers(OcpSolverKind::kFast);
  PreviewPlanner& reference = solvers.reference;
  PreviewPlanner& planner = solvers.planner;
  const CwOptions& options = solvers.options;
  CurveWarning reference_warning(options.warning, options.rider.ax_brake_max);
  CurveWarning warning(options.warning, options.rider.ax_brake_max);
  const SyntheticRoad road = benchmark_approach();
  VehicleState state;
  state.speed = 25.0;
  std::vector<WarningLevel> expected_levels, levels;
  int own = 0, plans = 0;
  for (double s = 0.0; s <= 270.0; s += 2.5, ++plans) {
    const double now = 0.1 * plans;
    const RoadAhead ahead = road.ahead(s);
    const PreviewManoeuvre expected = reference.plan(state, ahead);
    const PreviewManoeuvre& plan = planner.plan(state, ahead);
    ASSERT_EQ(expected.status, PlanStatus::kOk) << s;
    ASSERT_EQ(plan.status, PlanStatus::kOk) << s;
    own += std::string(plan.solved_by) == "fast";
    EXPECT_NEAR(plan.cost, expected.cost, 0.01 * std::abs(expected.cost)) << "at s = " << s;
    for (std::size_t k = 0; k < plan.size(); ++k)
      ASSERT_NEAR(plan.u[k], expected.u[k], 0.1) << "speed at node " << k << ", s = " << s;
    expected_levels.push_back(reference_warning.update(now, expected, 25.0, ahead).level);
    levels.push_back(warning.update(now, plan, 25.0, ahead).level);
  }
  EXPECT_GE(own, plans - 1) << "the fast solver solved on its own";
  EXPECT_NE(std::find(expected_levels.begin(), expected_levels.end(), WarningLevel::kImminent),
            expected_levels.end())
      << "the approach reaches IMMINENT";
  expect_levels_as_ipopts(levels, expected_levels);
}

// The real-time iterations at 100 Hz (0.25 m at 25 m/s) on the same approach, the last 90 m
// before the curve, where the warning rises: the warning level of every cycle is Ipopt's, or
// differs from it only at a threshold crossing, by one cycle.
TEST(Solvers, RealTimeIterationsWarnAsIpoptDoesAtSensorRate) {
  AgainstIpopt solvers(OcpSolverKind::kRti);
  PreviewPlanner& reference = solvers.reference;
  PreviewPlanner& planner = solvers.planner;
  const CwOptions& options = solvers.options;
  CurveWarning reference_warning(options.warning, options.rider.ax_brake_max);
  CurveWarning warning(options.warning, options.rider.ax_brake_max);
  const SyntheticRoad road = benchmark_approach();
  VehicleState state;
  state.speed = 25.0;
  std::vector<WarningLevel> expected, levels;
  int real_time = 0;
  for (int k = 0; k <= 360; ++k) {
    const double s = 200.0 + 0.25 * k, now = 0.01 * k;
    const RoadAhead ahead = road.ahead(s);
    expected.push_back(
        reference_warning.update(now, reference.plan(state, ahead), 25.0, ahead).level);
    const PreviewManoeuvre& plan = planner.plan(state, ahead);
    real_time += std::string(plan.solved_by) == "rti";
    levels.push_back(warning.update(now, plan, 25.0, ahead).level);
  }
  EXPECT_GE(real_time, 355) << "plans by the real-time iterations themselves";
  EXPECT_NE(std::find(expected.begin(), expected.end(), WarningLevel::kImminent), expected.end())
      << "the approach reaches IMMINENT";
  expect_levels_as_ipopts(levels, expected);
}

}  // namespace
}  // namespace aras::cw
