// The evaluation of recorded rides (paper section 4): warning episodes and their lead times,
// the warnings judged against the simulator's truth (false alarms, missed curves), the rider's
// mean response around warning onsets per HMI setup (Fig. 10), the planner's solver figures and
// each subscription's deadline misses. Pure functions of Rides; the tool draws and writes them.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "aras/eval/options.hpp"
#include "aras/eval/ride.hpp"

namespace aras::eval {

// Whether a warning was needed, judged against the truth: would the rider, carrying on as it
// was at the onset (its speed and longitudinal acceleration held), have entered the curve
// faster than the envelope allows there?
enum class Need { kNotJudged, kNeeded, kNotNeeded };
const char* to_string(Need need);  // "not judged", "needed", "not needed"

// A curve warning judged by the definitions every test and report uses (README, "Judged against
// the truth"), and what became of a curve: a warning is in time when its onset is between the
// rider's reaction time and `max_lead` before the last comfortable braking point, early before
// that, late after; false when the curve asks for at most `false_alarm_use` of the envelope;
// tolerated between that and the envelope; a repeat when an earlier warning was about the same
// curve. A curve that needed a warning and got none is missed; one that needed none and got none
// is "none".
enum class Verdict {
  kNotJudged,
  kInTime,
  kEarly,
  kLate,
  kMissed,
  kFalse,
  kTolerated,
  kRepeat,
  kNone
};
// "not judged", "in time", "early", "late", "missed", "false", "tolerated", "repeat", "none"
const char* to_string(Verdict verdict);

// One truth sample inside a curve.
struct CurvePoint {
  double distance = 0.0;   // ridden distance [m]
  double curvature = 0.0;  // of the lane centre, + left [1/m]
};

// The last comfortable braking point of a curve for a rider at `speed` holding it: the largest
// ridden distance from which braking at `deceleration` keeps u^2 |kappa| within `lateral_limit`
// at every point of the curve at or beyond `from`, clothoids included (with constant braking
// from b, u(s)^2 = speed^2 - 2 deceleration (s - b)). None when that speed needs no braking.
// speed [m/s], lateral_limit [m/s^2], deceleration [m/s^2] > 0, from and the result [m].
std::optional<double> last_comfortable_braking_point(const std::vector<CurvePoint>& curve,
                                                     double from, double speed,
                                                     double lateral_limit, double deceleration);

// One warning of one function: from the sample that raised it (CAUTIONARY or IMMINENT) to the
// one that cleared it (NONE or UNAVAILABLE), or the end of the log.
struct WarningEpisode {
  ArasFunction function = ArasFunction::kCurveWarning;
  double onset = 0.0;  // [s]
  double end = 0.0;    // [s]
  WarningLevel onset_level = WarningLevel::kCautionary;
  WarningLevel max_level = WarningLevel::kCautionary;
  double distance_to_event = -1.0;  // the function's own, at the onset [m]
  double time_to_event = -1.0;      // the function's own, at the onset [s]
  std::string reason;               // at the onset [-]
  // Against the truth (curve warnings of a simulated ride; otherwise as initialised):
  int curve = -1;                 // index into RideEvaluation::curves, -1 none [-]
  double onset_distance = -1.0;   // ridden distance at the onset [m]
  double lead_time = -1.0;        // onset to the curve's entry, 0 inside it [s]
  double projected_speed = -1.0;  // at the curve's apex carrying on as at the onset [m/s]
  Need need = Need::kNotJudged;
  // The curve's demand on the rider carrying on as at the onset (its speed, and its slowing if
  // it was slowing): the largest u^2 |kappa| / ay_max over what is left of the curve [-].
  double demand = -1.0;
  // The last comfortable braking point at the onset's speed held, -1 none [m], and the time from
  // the onset to it at that speed, negative past it, NaN when there is none [s].
  double braking_point = -1.0;
  double braking_point_lead = std::numeric_limits<double>::quiet_NaN();
  Verdict verdict = Verdict::kNotJudged;
};

// One curve of the ridden lane (truth), where |kappa| >= curve_curvature with one sign.
struct RiddenCurve {
  double start = 0.0;             // ridden distance at entry [m]
  double end = 0.0;               // at exit [m]
  double apex = 0.0;              // where |kappa| is largest [m]
  double peak_curvature = 0.0;    // signed, + left [1/m]
  double entry_time = 0.0;        // [s]
  double exit_time = 0.0;         // [s]
  double entry_speed = 0.0;       // [m/s]
  double envelope_speed = 0.0;    // the fastest steady speed at the apex inside the envelope [m/s]
  double max_envelope_use = 0.0;  // ridden, over the curve, the diamond's (a_x and a_y) [-]
  // The curve's own demand: u^2 |kappa| over the envelope's lateral limit. Beyond the envelope
  // is judged on it, so that braking in a curve for something else (a car ahead, a lower limit)
  // does not count as a curve taken too fast.
  double max_lateral_use = 0.0;    // [-]
  bool beyond_envelope = false;    // max_lateral_use above the limit [-]
  int warnings = 0;                // curve-warning episodes about it [-]
  std::vector<CurvePoint> points;  // the truth's samples in it
  // Needed a warning: the rider passed its last comfortable braking point at the speed it had
  // there, or its first warning found the rider carrying on beyond the envelope [-].
  bool needed = false;
  double braking_time = -1.0;   // when the rider passed that point, -1 never [s]
  double braking_point = -1.0;  // where [m]
  double lead = std::numeric_limits<double>::quiet_NaN();  // its first warning's [s]
  Verdict verdict = Verdict::kNone;  // its first warning's, or missed, or none
  bool missed = false;               // needed, and no warning about it in time (late or none) [-]
};

struct SolverStatistics {
  std::size_t plans = 0, ok = 0, degraded = 0, failed = 0;  // [-]
  double rate = 0.0;                                        // plans per second of log [Hz]
  double solve_mean = 0.0, solve_p50 = 0.0, solve_p95 = 0.0, solve_p99 = 0.0,
         solve_max = 0.0;            // [s]
  double iterations_mean = 0.0;      // [-]
  std::uint32_t iterations_max = 0;  // [-]
  // The planning period as ridden (the median time between two plans) and the plans whose solve
  // took longer: on the vehicle's clock, overruns [s], [-].
  double period = 0.0;
  std::size_t over_period = 0;
};

struct RideEvaluation {
  std::vector<WarningEpisode> episodes;  // every function's, in onset order
  std::vector<RiddenCurve> curves;       // empty without truth
  SolverStatistics solver;
  double duration = 0.0;  // from the first to the last sample of the series read [s]
};

// Splits one function's samples into episodes (samples of other functions are skipped).
std::vector<WarningEpisode> warning_episodes(const std::vector<WarningSample>& samples,
                                             ArasFunction function);

// The curves of a simulated ride and how they were ridden.
std::vector<RiddenCurve> ridden_curves(const std::vector<TruthSample>& truth,
                                       const EvalOptions& options);

SolverStatistics solver_statistics(const std::vector<PreviewPlan>& plans);

// Curve warnings of one ride by verdict, and its curves that needed one and were missed.
struct VerdictCounts {
  std::size_t warnings = 0, in_time = 0, early = 0, late = 0, false_alarms = 0, tolerated = 0,
              repeats = 0, not_judged = 0;  // curve-warning episodes [-]
  std::size_t needed = 0, missed = 0;       // curves [-]
};
VerdictCounts verdict_counts(const RideEvaluation& evaluation);

// Everything per ride; curve warnings are judged when the ride has truth.
RideEvaluation evaluate(const Ride& ride, const EvalOptions& options);

// Fig. 10 for one HMI setup: the mean and standard deviation across onsets at each time of the
// window, and the means after the onset.
struct RiderResponse {
  std::string setup;           // [-]
  std::size_t events = 0;      // onsets averaged [-]
  std::size_t incomplete = 0;  // onsets whose window the log does not cover [-]
  std::vector<double> time;    // relative to the onset [s]
  std::vector<double> throttle_mean, throttle_std;  // [-]
  std::vector<double> accel_mean, accel_std;        // [m/s^2]
  double throttle_after = 0.0;  // mean over [response_from, after] and the events [-]
  double accel_after = 0.0;     // the same for the longitudinal acceleration [m/s^2]
};

// One response per setup present, in the order off, acceptance, effective, then any other.
std::vector<RiderResponse> rider_responses(const std::vector<Ride>& rides,
                                           const std::vector<RideEvaluation>& evaluations,
                                           const ResponseOptions& options);

// The onset times Fig. 10 averages for one ride: the chosen functions' onsets, each at least
// min_separation after the previous one counted [s].
std::vector<double> response_onsets(const RideEvaluation& evaluation,
                                    const ResponseOptions& options);

// Linear interpolation of a time series at `time`; false outside it.
template <class Sample>
bool interpolate(const std::vector<Sample>& series, double Sample::*field, double time,
                 double& out);

}  // namespace aras::eval

#include "aras/eval/interpolate.hpp"
