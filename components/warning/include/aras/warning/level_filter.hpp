// The warning level of an ARAS function, from one scalar risk measure assessed every step. What
// the rider sees must not chatter and must not jump: two thresholds give CAUTIONARY and IMMINENT,
// a level clears only past a hysteresis band and after a hold time, and it rises one level per
// step, so IMMINENT always follows CAUTIONARY. A failed assessment must not clear a warning, but a
// function that has not been able to assess for a while says so (UNAVAILABLE) rather than keep a
// level it can no longer vouch for. The measure is the function's own (the curve warning's initial
// preview jerk, a speed alert's overspeed, a collision warning's time to collision): the filter
// knows only the thresholds.
#pragma once

namespace aras::warning {

// The levels of aras/warning (idl/warning.idl), the same for every function.
enum class WarningLevel { kNone, kCautionary, kImminent, kUnavailable };

const char* to_string(WarningLevel level);

// Thresholds are in the unit of the function's measure, and their order says which way risk
// grows: imminent below cautionary for a measure that falls as risk rises (a jerk, a time to
// collision), above it for one that rises (an overspeed). No defaults for the thresholds: every
// function calibrates its own, and a filter with equal thresholds is refused.
struct LevelFilterOptions {
  double cautionary = 0.0;  // CAUTIONARY from this measure on [unit of the measure], finite
  double imminent = 0.0;    // IMMINENT from this measure on [unit of the measure], != cautionary
  // A level clears only once the measure is this far back on the safe side of its threshold
  // [unit of the measure] >= 0.
  double hysteresis = 0.0;
  double hold_time = 0.0;          // a raised level lasts at least this long [s] >= 0
  double unavailable_after = 0.0;  // failed assessments for this long give UNAVAILABLE [s] >= 0
};

class LevelFilter {
 public:
  // Throws std::invalid_argument for options outside the ranges above.
  explicit LevelFilter(const LevelFilterOptions& options);

  // The level `measure` calls for by the thresholds alone, replacing `current`: a threshold is
  // crossed towards risk at its value, back only past the hysteresis. UNAVAILABLE counts as NONE.
  WarningLevel classify(double measure, WarningLevel current) const;

  // A step with an assessment at monotonic time `now` [s]. `proposal` (NONE, CAUTIONARY or
  // IMMINENT: classify() of this step's measure, or what the function's own rules demand) rises at
  // most one level and falls only after the hold time; a `degraded` assessment (made from
  // fallback data, such as an old plan) may raise the level but never lower it.
  WarningLevel update(double now, WarningLevel proposal, bool degraded);

  // A step whose assessment failed, at `now` [s]: the level holds until the failures have lasted
  // unavailable_after, then it is UNAVAILABLE and fail() returns true.
  bool fail(double now);

  // The function cannot trust its inputs: UNAVAILABLE until the next update().
  void set_unavailable();

  WarningLevel level() const { return level_; }
  // How long the assessments have failed in a row at `now`, 0 after a successful one [s].
  double failing_for(double now) const;
  const LevelFilterOptions& options() const { return options_; }

 private:
  bool reaches(double measure, double threshold) const;
  bool short_of_clearing(double measure, double threshold) const;

  LevelFilterOptions options_;
  double risk_sign_;  // +1 when the measure rises with risk, -1 when it falls [-]
  WarningLevel level_ = WarningLevel::kNone;
  double raised_at_ = -1e300;       // when the level last rose [s]
  double first_failure_at_ = -1.0;  // start of the current run of failures, -1 none [s]
};

}  // namespace aras::warning
