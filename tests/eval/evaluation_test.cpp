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

TEST(TruthJudgement, AWarningRaisedInsideACurveTakenTooFastIsLateForIt) {
  Ride ride = s_bends(25.0);
  ride.warnings = {cw(12.5, WarningLevel::kCautionary, 0.0), cw(13.0, WarningLevel::kNone)};
  const RideEvaluation e = evaluate(ride, options());
  EXPECT_EQ(e.episodes[0].curve, 0);  // still 1.56 of the envelope in what is left of it
  EXPECT_EQ(e.episodes[0].verdict, Verdict::kLate);
  EXPECT_NEAR(e.episodes[0].braking_point_lead, (275.0 - 312.5) / 25.0, 0.02);
  EXPECT_TRUE(e.curves[0].missed);
  EXPECT_EQ(e.curves[1].verdict, Verdict::kMissed);  // passed its braking point, no warning
  EXPECT_TRUE(e.curves[1].missed);
}

// Points every 0.25 m of a curve with a clothoid from 0 at `clothoid_from` to 0.01 1/m (100 m
// radius) at 300 m, then the arc to 400 m.
std::vector<CurvePoint> clothoid_into_arc(double clothoid_from) {
  std::vector<CurvePoint> points;
  for (double s = clothoid_from; s <= 400.0; s += 0.25)
    points.push_back({s, s < 300.0 ? 0.01 * (s - clothoid_from) / (300.0 - clothoid_from) : 0.01});
  return points;
}

TEST(LastComfortableBrakingPoint, IsWhereBrakingComfortablyReachesTheEnvelopeSpeedInTime) {
  // No clothoid: the envelope speed is sqrt(4 m/s^2 * 100 m) = 20 m/s from 300 m on; braking at
  // 3 m/s^2 from 25 m/s takes (625 - 400) / 6 = 37.5 m to reach it.
  const auto arc = last_comfortable_braking_point(clothoid_into_arc(300.0), 0.0, 25.0, 4.0, 3.0);
  ASSERT_TRUE(arc.has_value());
  EXPECT_NEAR(*arc, 262.5, 1e-9);
  // A 100 m clothoid: kappa = (s - 200) / 10^4, so braking from b reaches s when
  // b = s - 625/6 + (4 * 10^4 / 6) / (s - 200), least at s - 200 = sqrt(4 * 10^4 / 6) = 81.6 m:
  // b = 200 + 2 sqrt(4 * 10^4 / 6) - 625/6 = 259.13 m, the clothoid's point deciding it.
  const auto clothoid =
      last_comfortable_braking_point(clothoid_into_arc(200.0), 0.0, 25.0, 4.0, 3.0);
  ASSERT_TRUE(clothoid.has_value());
  EXPECT_NEAR(*clothoid, 200.0 + 2.0 * std::sqrt(4e4 / 6.0) - 625.0 / 6.0, 0.01);
  // At or below the envelope speed there is nothing to brake for; past a point, it is not asked.
  EXPECT_FALSE(last_comfortable_braking_point(clothoid_into_arc(200.0), 0.0, 20.0, 4.0, 3.0));
  const auto inside =
      last_comfortable_braking_point(clothoid_into_arc(300.0), 350.0, 25.0, 4.0, 3.0);
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(*inside, 350.0 - 37.5, 1e-9);  // behind the rider: late whatever it does
}

TEST(TruthJudgement, AWarningIsInTimeFromTheReactionTimeToFiveSecondsBeforeTheBrakingPoint) {
  // 25 m/s into the 100 m left-hander at 300 m: its last comfortable braking point is 262.5 m,
  // passed at 10.5 s.
  const auto verdict_at = [](double onset) {
    Ride ride = s_bends(25.0);
    ride.warnings = {cw(onset, WarningLevel::kCautionary), cw(onset + 1.0, WarningLevel::kNone)};
    return evaluate(ride, options());
  };
  const RideEvaluation in_time = verdict_at(9.0);
  EXPECT_EQ(in_time.episodes[0].verdict, Verdict::kInTime);
  EXPECT_NEAR(in_time.episodes[0].braking_point, 262.5, 0.3);
  EXPECT_NEAR(in_time.episodes[0].braking_point_lead, 1.5, 0.02);
  EXPECT_NEAR(in_time.curves[0].braking_time, 10.5, 0.02);
  EXPECT_TRUE(in_time.curves[0].needed);
  EXPECT_EQ(in_time.curves[0].verdict, Verdict::kInTime);
  EXPECT_FALSE(in_time.curves[0].missed);
  EXPECT_EQ(verdict_at(5.6).episodes[0].verdict, Verdict::kInTime);  // 4.9 s
  EXPECT_EQ(verdict_at(5.0).episodes[0].verdict, Verdict::kEarly);   // 5.5 s
  EXPECT_FALSE(verdict_at(5.0).curves[0].missed);
  const RideEvaluation late = verdict_at(10.0);  // 0.5 s: less than the reaction time
  EXPECT_EQ(late.episodes[0].verdict, Verdict::kLate);
  EXPECT_EQ(late.curves[0].verdict, Verdict::kLate);
  EXPECT_TRUE(late.curves[0].missed);
  const VerdictCounts n = verdict_counts(late);
  EXPECT_EQ(n.late, 1u);
  EXPECT_EQ(n.needed, 2u);  // the right-hander's braking point (362.5 m) is passed too
  EXPECT_EQ(n.missed, 2u);
}

TEST(TruthJudgement, ACurveThatAsksLittleGetsAFalseOrToleratedWarningAndASecondIsARepeat) {
  Ride slow = s_bends(12.0);  // 0.36 of the envelope
  slow.warnings = {cw(20.0, WarningLevel::kCautionary), cw(21.0, WarningLevel::kNone)};
  const RideEvaluation f = evaluate(slow, options());
  EXPECT_EQ(f.episodes[0].verdict, Verdict::kFalse);
  EXPECT_NEAR(f.episodes[0].demand, 0.36, 1e-9);
  EXPECT_EQ(f.curves[0].verdict, Verdict::kFalse);
  EXPECT_FALSE(f.curves[0].needed);
  Ride near = s_bends(19.0);  // 0.90: more than a false alarm's 0.8, within the envelope
  near.warnings = {cw(12.0, WarningLevel::kCautionary), cw(12.5, WarningLevel::kNone),
                   cw(13.0, WarningLevel::kCautionary), cw(14.0, WarningLevel::kNone)};
  const RideEvaluation t = evaluate(near, options());
  ASSERT_EQ(t.episodes.size(), 2u);
  EXPECT_EQ(t.episodes[0].verdict, Verdict::kTolerated);
  EXPECT_EQ(t.episodes[1].verdict, Verdict::kRepeat);
  EXPECT_EQ(t.curves[0].warnings, 2);
  EXPECT_EQ(verdict_counts(t).repeats, 1u);
}

TEST(TruthJudgement, ARiderBrakingComfortablyInTimeNeverPassesTheBrakingPoint) {
  const RideEvaluation braking = evaluate(s_bends(25.0, -3.0, 10.0), options());  // from 250 m
  EXPECT_LT(braking.curves[0].braking_time, 0.0);
  EXPECT_FALSE(braking.curves[0].needed);
  EXPECT_EQ(braking.curves[0].verdict, Verdict::kNone);
  const RideEvaluation braking_late = evaluate(s_bends(25.0, -3.0, 11.0), options());
  EXPECT_NEAR(braking_late.curves[0].braking_time, 10.5, 0.02);
  EXPECT_EQ(braking_late.curves[0].verdict, Verdict::kMissed);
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
  EXPECT_NEAR(s.period, 0.1, 1e-12);
  EXPECT_LE(s.over_period, 1u);  // 10 to 100 ms: at most the last, on the 0.1 s period
  plans[4].solve_time = 0.15;
  EXPECT_EQ(solver_statistics(plans).over_period, s.over_period + 1);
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
  EXPECT_NE(text.find("2 curves ridden, 2 beyond the envelope's lateral limit. Curve warnings: 1 "
                      "(1 in time, 0 late, 0 early, 0 false, 0 tolerated, 0 repeated, 0 not "
                      "judged); curves that needed one: 2, missed: 1."),
            std::string::npos)
      << text;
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
            "curve,onset_distance,lead_time,projected_speed,need,reason,demand,braking_point,"
            "braking_point_lead,verdict");
  EXPECT_NE(csv.str().find(",needed,\"initial preview jerk -5.2 m/s^3, a | b\","),
            std::string::npos)
      << csv.str();
  EXPECT_NE(csv.str().find(",in time\n"), std::string::npos) << csv.str();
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
