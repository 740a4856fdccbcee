#include "aras/warning/level_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aras::warning {

namespace {

// Severity order; UNAVAILABLE says nothing about risk, so it ranks with NONE.
int rank(WarningLevel level) {
  switch (level) {
    case WarningLevel::kCautionary:
      return 1;
    case WarningLevel::kImminent:
      return 2;
    default:
      return 0;
  }
}

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("warning level filter: " + what);
}

}  // namespace

const char* to_string(WarningLevel level) {
  switch (level) {
    case WarningLevel::kNone:
      return "none";
    case WarningLevel::kCautionary:
      return "cautionary";
    case WarningLevel::kImminent:
      return "imminent";
    case WarningLevel::kUnavailable:
      return "unavailable";
  }
  return "unavailable";
}

LevelFilter::LevelFilter(const LevelFilterOptions& options)
    : options_(options), risk_sign_(options.imminent > options.cautionary ? 1.0 : -1.0) {
  require(std::isfinite(options.cautionary) && std::isfinite(options.imminent),
          "thresholds must be finite");
  require(options.cautionary != options.imminent, "cautionary and imminent thresholds are equal");
  require(std::isfinite(options.hysteresis) && options.hysteresis >= 0.0,
          "hysteresis must be >= 0");
  require(std::isfinite(options.hold_time) && options.hold_time >= 0.0, "hold_time must be >= 0");
  require(std::isfinite(options.unavailable_after) && options.unavailable_after >= 0.0,
          "unavailable_after must be >= 0");
}

// Both compare in "risk" coordinates (the measure times risk_sign_), where more is riskier;
// negation is exact, so a falling measure is judged exactly as `measure <= threshold`.
bool LevelFilter::reaches(double measure, double threshold) const {
  return risk_sign_ * measure >= risk_sign_ * threshold;
}

bool LevelFilter::short_of_clearing(double measure, double threshold) const {
  return risk_sign_ * measure > risk_sign_ * threshold - options_.hysteresis;
}

WarningLevel LevelFilter::classify(double measure, WarningLevel current) const {
  const int held = rank(current);
  if (reaches(measure, options_.imminent) ||
      (held == 2 && short_of_clearing(measure, options_.imminent))) {
    return WarningLevel::kImminent;
  }
  if (reaches(measure, options_.cautionary) ||
      (held >= 1 && short_of_clearing(measure, options_.cautionary))) {
    return WarningLevel::kCautionary;
  }
  return WarningLevel::kNone;
}

WarningLevel LevelFilter::update(double now, WarningLevel proposal, bool degraded) {
  if (proposal == WarningLevel::kUnavailable) {
    throw std::invalid_argument("warning level filter: UNAVAILABLE is not a proposal");
  }
  const WarningLevel previous = level_ == WarningLevel::kUnavailable ? WarningLevel::kNone : level_;
  first_failure_at_ = -1.0;
  WarningLevel level = proposal;
  if (rank(level) > rank(previous) + 1) level = WarningLevel::kCautionary;
  if (degraded && rank(level) < rank(previous)) level = previous;
  if (rank(level) < rank(previous) && now - raised_at_ < options_.hold_time) level = previous;
  if (rank(level) > rank(previous)) raised_at_ = now;
  level_ = level;
  return level_;
}

bool LevelFilter::fail(double now) {
  if (first_failure_at_ < 0.0) first_failure_at_ = now;
  if (now - first_failure_at_ < options_.unavailable_after) return false;
  level_ = WarningLevel::kUnavailable;
  return true;
}

void LevelFilter::set_unavailable() { level_ = WarningLevel::kUnavailable; }

double LevelFilter::failing_for(double now) const {
  return first_failure_at_ < 0.0 ? 0.0 : now - first_failure_at_;
}

}  // namespace aras::warning
