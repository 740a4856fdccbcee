// The evaluation's core on rides built here: episodes, curves and their judgement against the
// truth, the rider's response per setup, solver figures, the report and tables.
#include "aras/eval/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "aras/eval/report.hpp"
#include "aras/runtime/config.hpp"
#include "aras/runtime/paths.hpp"

namespace aras::eval {
namespace {

EvalOptions options() {
  EvalOptions o;  // the normal rider: ay_max 4 m/s^2, brake 4 m/s^2
  o.truth.curve_curvature = 0.002;
  o.truth.envelope_limit = 1.0;
  o.truth.warn_window = 10.0;
  return o;
}

WarningSample cw(double time, WarningLevel level, double to_event = -1.0) {
  WarningSample w;
  w.time = time;
  w.function = ArasFunction::kCurveWarning;
  w.level = level;
  w.distance_to_event = to_event;
  return w;
}

// A ride at `speed` [m/s] with acceleration `accel` [m/s^2] from `from` [s] on, along a
// straight, then a left curve of radius 100 m from 300 m to 400 m, then a right one to 500 m.
Ride s_bends(double speed, double accel = 0.0, double from = 1e9) {
  Ride ride;
  double d = 0.0, u = speed;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * 0.01;
    const double a = t >= from && u > 1.0 ? accel : 0.0;
    const double kappa = d >= 300.0 && d < 400.0 ? 0.01 : d >= 400.0 && d < 500.0 ? -0.01 : 0.0;
    ride.truth.push_back({t, d, u, a, kappa});
    ride.motion.push_back({t, u, a});
    ride.rider_inputs.push_back({t, a < 0.0 ? 0.0 : 0.2, 0.0});
    d += u * 0.01;
    u = std::max(1.0, u + a * 0.01);
  }
  return ride;
}

TEST(WarningEpisodes, RunFromTheRaisingSampleToTheClearingOne) {
  const std::vector<WarningSample> samples{
      cw(0.0, WarningLevel::kNone),       cw(1.0, WarningLevel::kCautionary, 40.0),
      cw(1.1, WarningLevel::kImminent),   cw(1.2, WarningLevel::kCautionary),
      cw(1.5, WarningLevel::kNone),       cw(2.0, WarningLevel::kUnavailable),
      cw(3.0, WarningLevel::kCautionary), cw(3.1, WarningLevel::kUnavailable),
      cw(4.0, WarningLevel::kImminent)};
  const auto episodes = warning_episodes(samples, ArasFunction::kCurveWarning);
  ASSERT_EQ(episodes.size(), 3u);
  EXPECT_DOUBLE_EQ(episodes[0].onset, 1.0);
  EXPECT_DOUBLE_EQ(episodes[0].end, 1.5);
  EXPECT_DOUBLE_EQ(episodes[0].distance_to_event, 40.0);
  EXPECT_EQ(episodes[0].max_level, WarningLevel::kImminent);
  EXPECT_DOUBLE_EQ(episodes[1].end, 3.1);  // UNAVAILABLE ends a warning too
  EXPECT_EQ(episodes[2].onset_level, WarningLevel::kImminent);
  EXPECT_DOUBLE_EQ(episodes[2].end, 4.0);  // still up when the log ends
  EXPECT_TRUE(warning_episodes(samples, ArasFunction::kSpeedAlert).empty());
}

TEST(RiddenCurves, SplitWhereTheCurvatureChangesSign) {
  const Ride ride = s_bends(15.0);
  const auto curves = ridden_curves(ride.truth, options());
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_NEAR(curves[0].start, 300.0, 0.2);
  EXPECT_NEAR(curves[0].end, 400.0, 0.2);
  EXPECT_GT(curves[0].peak_curvature, 0.0);
  EXPECT_LT(curves[1].peak_curvature, 0.0);
  EXPECT_NEAR(curves[0].envelope_speed, 20.0, 1e-9);  // sqrt(4 m/s^2 * 100 m)
  EXPECT_NEAR(curves[0].max_lateral_use, 15.0 * 15.0 * 0.01 / 4.0, 1e-9);
  EXPECT_FALSE(curves[0].beyond_envelope);
  EXPECT_TRUE(ridden_curves(s_bends(21.0).truth, options())[0].beyond_envelope);
}

TEST(TruthJudgement, AWarningBeforeACurveTakenTooFastIsNeededAndTimesItsLead) {
  Ride ride = s_bends(25.0);  // 25 m/s into a curve whose envelope speed is 20 m/s
  ride.warnings = {cw(0.0, WarningLevel::kNone), cw(9.0, WarningLevel::kCautionary, 75.0),
                   cw(11.0, WarningLevel::kNone)};
  const RideEvaluation e = evaluate(ride, options());
  ASSERT_EQ(e.episodes.size(), 1u);
  const WarningEpisode& w = e.episodes[0];
  EXPECT_EQ(w.curve, 0);
  EXPECT_EQ(w.need, Need::kNeeded);
  EXPECT_NEAR(w.lead_time, 12.0 - 9.0, 0.02);  // the curve starts at 300 m = 12 s
  EXPECT_NEAR(w.projected_speed, 25.0, 1e-9);
  EXPECT_EQ(e.curves[0].warnings, 1);
  EXPECT_FALSE(e.curves[0].missed);
  EXPECT_TRUE(e.curves[1].beyond_envelope);
  EXPECT_TRUE(e.curves[1].missed);  // the right-hander: the one warning was about the first
}

TEST(TruthJudgement, AWarningToARiderAlreadySlowingEnoughIsAFalseAlarm) {
  // Braking at 1 m/s^2 from 25 m/s at 4 s: at 300 m it is down to 15 m/s.
  Ride ride = s_bends(25.0, -1.0, 4.0);
  ride.warnings = {cw(6.0, WarningLevel::kCautionary, 90.0), cw(7.0, WarningLevel::kNone)};
  const RideEvaluation e = evaluate(ride, options());
  ASSERT_EQ(e.episodes.size(), 1u);
  ASSERT_EQ(e.curves.size(), 2u);
  EXPECT_EQ(e.episodes[0].curve, 0);
  EXPECT_EQ(e.episodes[0].need, Need::kNotNeeded);
  EXPECT_LT(e.episodes[0].projected_speed, e.curves[0].envelope_speed);
}

TEST(TruthJudgement, AWarningInsideACurveTakenTooFastIsAboutTheNextAndTheFirstIsMissed) {
  Ride ride = s_bends(25.0);
  ride.warnings = {cw(12.5, WarningLevel::kCautionary, 0.0), cw(13.0, WarningLevel::kNone)};
  const RideEvaluation e = evaluate(ride, options());
  EXPECT_EQ(e.episodes[0].curve, 1);  // past the left-hander's apex: about the right-hander
  EXPECT_NEAR(e.episodes[0].lead_time, 16.0 - 12.5, 0.02);
  EXPECT_EQ(e.episodes[0].need, Need::kNeeded);
  EXPECT_TRUE(e.curves[0].missed);
  EXPECT_FALSE(e.curves[1].missed);
}

TEST(TruthJudgement, AWarningNearTheEndOfTheTruthIsNotCalledAFalseAlarm) {
  Ride ride = s_bends(12.0);  // slow enough for both curves: no curve needs a warning
  ride.warnings = {cw(35.0, WarningLevel::kCautionary, 0.0), cw(36.0, WarningLevel::kNone)};
  const RideEvaluation e = evaluate(ride, options());
  EXPECT_EQ(e.episodes[0].need, Need::kNotJudged);  // the ride's truth ends 5 s later
  ride.warnings = {cw(20.0, WarningLevel::kCautionary, 0.0), cw(21.0, WarningLevel::kNone)};
  EXPECT_EQ(evaluate(ride, options()).episodes[0].need, Need::kNotNeeded);
}

TEST(TruthJudgement, WithoutTruthNothingIsJudged) {
  Ride ride = s_bends(25.0);
  ride.truth.clear();
  ride.warnings = {cw(9.0, WarningLevel::kCautionary, 75.0)};
  const RideEvaluation e = evaluate(ride, options());
  EXPECT_EQ(e.episodes[0].need, Need::kNotJudged);
  EXPECT_TRUE(e.curves.empty());
}

TEST(RiderResponses, AverageEachSetupsOnsetsWithTheirSpread) {
  Ride off = s_bends(25.0);
  off.metadata["hmi_setup"] = "off";
  off.warnings = {cw(9.0, WarningLevel::kCautionary), cw(9.5, WarningLevel::kNone),
                  cw(11.0, WarningLevel::kCautionary),  // within min_separation: the same event
                  cw(11.5, WarningLevel::kNone), cw(39.5, WarningLevel::kCautionary)};
  Ride on = s_bends(25.0, -3.0, 10.0);  // the rider brakes 1 s after the onset
  on.metadata["hmi_setup"] = "effective";
  on.warnings = {cw(9.0, WarningLevel::kCautionary), cw(10.0, WarningLevel::kNone)};
  Ride on_again = s_bends(25.0, -2.0, 10.0);
  on_again.metadata["hmi_setup"] = "effective";
  on_again.warnings = on.warnings;
  const std::vector<Ride> rides{on, off, on_again};
  const EvalOptions o = options();
  std::vector<RideEvaluation> e;
  for (const Ride& r : rides) e.push_back(evaluate(r, o));
  const auto responses = rider_responses(rides, e, o.response);
  ASSERT_EQ(responses.size(), 2u);
  EXPECT_EQ(responses[0].setup, "off");  // the baseline first
  EXPECT_EQ(responses[0].events, 1u);
  EXPECT_EQ(responses[0].incomplete, 1u);  // 39.5 s: the log ends before 5 s after it
  EXPECT_NEAR(responses[0].accel_after, 0.0, 1e-12);
  const RiderResponse& r = responses[1];
  EXPECT_EQ(r.events, 2u);
  ASSERT_EQ(r.time.size(), 121u);  // -1..5 s every 0.05 s
  EXPECT_NEAR(r.time.front(), -1.0, 1e-12);
  EXPECT_NEAR(r.accel_mean[20], 0.0, 1e-12);   // at the onset
  EXPECT_NEAR(r.accel_mean[100], -2.5, 1e-9);  // 4 s after: mean of -3 and -2
  EXPECT_NEAR(r.accel_std[100], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r.throttle_mean[100], 0.0, 1e-12);
  EXPECT_LT(r.accel_after, -1.5);
}

TEST(SolverStatistics, CountStatusesAndQuantiles) {
  std::vector<PreviewPlan> plans(10);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    plans[i].time = 0.1 * static_cast<double>(i);
    plans[i].status = i == 3   ? PlanStatus::kDegraded
                      : i == 7 ? PlanStatus::kFailed
                               : PlanStatus::kOk;
    plans[i].solve_time = 0.01 * static_cast<double>(i + 1);
    plans[i].iterations = static_cast<std::uint32_t>(i);
  }
  const SolverStatistics s = solver_statistics(plans);
  EXPECT_EQ(s.ok, 8u);
  EXPECT_EQ(s.degraded, 1u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_NEAR(s.rate, 10.0, 1e-9);
  EXPECT_NEAR(s.solve_max, 0.1, 1e-12);
  EXPECT_NEAR(s.solve_mean, 0.055, 1e-12);
  EXPECT_EQ(s.iterations_max, 9u);
}

TEST(Report, NamesFalseAlarmsMissedCurvesAndTheResponse) {
  Ride ride = s_bends(25.0);
  ride.file = "ride.mcap";
  ride.metadata["hmi_setup"] = "effective";
  ride.warnings = {cw(9.0, WarningLevel::kCautionary, 75.0), cw(11.0, WarningLevel::kNone)};
  ride.warnings[0].reason = "initial preview jerk -5.2 m/s^3, a | b";
  ride.deadlines = {{"cw", "aras/state/vehicle", 100, 3, true}};
  const EvalOptions o = options();
  const RideEvaluation e = evaluate(ride, o);
  const std::vector<Evaluated> rides{{ride, e}};
  const auto responses = rider_responses({ride}, {e}, o.response);
  std::ostringstream report;
  write_report(report, rides, responses, figure_plans(ride, e, o.figures), {"fig10.png"});
  const std::string text = report.str();
  EXPECT_NE(text.find("| curve_warning | 1 | 0 | 1 | 0 | 0 |"), std::string::npos) << text;
  EXPECT_NE(text.find("2 curves ridden, 2 beyond the envelope's lateral limit, 1 of them"),
            std::string::npos);
  EXPECT_NE(text.find("**missed**"), std::string::npos);
  EXPECT_NE(text.find("a / b"), std::string::npos);  // a pipe must not split the table
  EXPECT_NE(text.find("| cw | aras/state/vehicle | 100 | 3 | stale |"), std::string::npos);
  EXPECT_NE(text.find("| effective | 1 | 0 |"), std::string::npos);
  EXPECT_NE(text.find("no curve-warning onset"), std::string::npos);  // no plans in this ride
  EXPECT_NE(text.find("- fig10.png"), std::string::npos);

  std::ostringstream csv;
  write_warnings_csv(csv, rides);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "log,setup,function,onset,end,onset_level,max_level,distance_to_event,time_to_event,"
            "curve,onset_distance,lead_time,projected_speed,need,reason");
  EXPECT_NE(csv.str().find(",needed,\"initial preview jerk -5.2 m/s^3, a | b\""), std::string::npos)
      << csv.str();
}

TEST(FigurePlans, TakeThePlanThatRaisedTheWarningAndItsNeighbours) {
  Ride ride = s_bends(25.0);
  for (int i = 0; i < 50; ++i) {
    PreviewPlan p;
    p.time = 0.1 * i;
    p.s = {0.0, 1.0};
    p.u = {25.0, 24.0};
    ride.plans.push_back(p);
  }
  ride.warnings = {cw(2.0, WarningLevel::kCautionary), cw(2.5, WarningLevel::kNone),
                   cw(3.0, WarningLevel::kImminent)};
  const RideEvaluation e = evaluate(ride, options());
  FigureOptions f;
  f.plans_before = 0.5;
  f.plans_after = 0.3;
  const FigurePlans first = figure_plans(ride, e, f);
  ASSERT_NE(first.ride, nullptr);
  EXPECT_EQ(first.raising_plan, 20u);
  EXPECT_EQ(first.sequence.size(), 9u);  // 1.5 s .. 2.3 s
  f.onset = 2;
  EXPECT_EQ(figure_plans(ride, e, f).level, WarningLevel::kImminent);
  f.onset = 3;
  EXPECT_EQ(figure_plans(ride, e, f).ride, nullptr);
}

TEST(EvalOptions, LoadTheShippedFileAndNameABadFunction) {
  const auto config = runtime::ConfigNode::load_file(runtime::config_dir() + "/eval/eval.yaml");
  const EvalOptions o = load_eval_options(config);
  config.finish();
  EXPECT_EQ(o.rider.name, "normal");
  EXPECT_DOUBLE_EQ(o.truth.curve_curvature, 0.002);
  EXPECT_EQ(o.figures.formats.size(), 2u);

  std::ifstream file(config.file());
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string list = "functions: [curve_warning]";
  ASSERT_NE(text.find(list), std::string::npos);
  text.replace(text.find(list), list.size(), "functions: [curve_warning, lane_keeping]");
  const auto bad = runtime::ConfigNode::from_string(text, config.file());
  try {
    load_eval_options(bad);
    FAIL() << "lane_keeping accepted";
  } catch (const runtime::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("response.functions: 'lane_keeping' is not an ARAS"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aras::eval
