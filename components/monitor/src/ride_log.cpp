#include "aras/monitor/ride_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aras::monitor {

namespace {

bool warns(WarningLevel level) {
  return level == WarningLevel::kCautionary || level == WarningLevel::kImminent;
}

}  // namespace

const char* function_name(std::size_t function) {
  static const char* const kNames[kFunctionCount] = {"curve_warning", "speed_alert",
                                                     "frontal_collision_warning",
                                                     "intersection_support", "lane_change_support"};
  return function < kFunctionCount ? kNames[function] : "?";
}

void RideLog::seen(double time) {
  if (first_time_ < 0.0) first_time_ = time;
  last_time_ = std::max(last_time_, time);
}

void RideLog::on_position(double time, double distance, double speed) {
  seen(time);
  distance_ = distance;
  speed_ = speed;
}

std::string RideLog::header() {
  char text[160];
  std::snprintf(text, sizeof text, "%8s %8s %7s  %-26s %-12s %9s %9s  %s", "t [s]", "s [m]",
                "v [m/s]", "function", "level", "to [m]", "a [m/s2]", "HMI devices");
  return text;
}

std::string RideLog::line_for(double time, const std::string& what, const std::string& level,
                              double distance_to_event, double accel) const {
  char text[256];
  char to[16] = "-";
  if (distance_to_event >= 0.0) std::snprintf(to, sizeof to, "%.1f", distance_to_event);
  std::snprintf(text, sizeof text, "%8.2f %8.1f %7.1f  %-26s %-12s %9s %9.1f  %s", time, distance_,
                speed_, what.c_str(), level.c_str(), to, accel, devices_.c_str());
  return text;
}

bool RideLog::on_warning(const WarningEvent& w, std::string& line) {
  seen(w.time);
  if (w.function >= kFunctionCount) return false;
  WarningLevel& level = levels_[w.function];
  if (w.level == level) return false;
  if (warns(w.level) && !warns(level)) {
    ++warnings_[w.function];
    if (w.function == 0 && w.time_to_event >= 0.0) lead_times_.push_back(w.time_to_event);
  }
  level = w.level;
  std::string name = warning::to_string(w.level);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::toupper(c); });
  line =
      line_for(w.time, function_name(w.function), name, w.distance_to_event, w.recommended_accel);
  if (!w.reason.empty() && w.level != WarningLevel::kNone) line += "  | " + w.reason;
  return true;
}

bool RideLog::on_hmi(double time, const std::string& devices, std::string& line) {
  seen(time);
  if (devices == devices_) return false;
  devices_ = devices;
  line = line_for(time, "hmi", "", -1.0, 0.0);
  return true;
}

void RideLog::on_plan(double time, double solve_time) {
  if (first_plan_ < 0.0) first_plan_ = time;
  last_plan_ = time;
  solve_times_.push_back(solve_time);
}

Summary RideLog::summary() const {
  Summary s;
  s.warnings = warnings_;
  s.curve_lead_times = lead_times_;
  s.plans = static_cast<int>(solve_times_.size());
  if (s.plans > 1 && last_plan_ > first_plan_)
    s.planner_rate = (s.plans - 1) / (last_plan_ - first_plan_);
  if (!solve_times_.empty()) {
    std::vector<double> sorted = solve_times_;
    std::sort(sorted.begin(), sorted.end());
    // Nearest rank: the smallest value at or above 99 % of the solves.
    const auto rank =
        static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size())));
    s.solve_time_p99 = sorted[rank - 1];
    s.solve_time_max = sorted.back();
  }
  s.ride_time = first_time_ < 0.0 ? 0.0 : last_time_ - first_time_;
  return s;
}

std::vector<std::string> RideLog::format(const Summary& s) {
  std::vector<std::string> out;
  char text[256];
  std::snprintf(text, sizeof text, "ride: %.1f s simulated", s.ride_time);
  out.emplace_back(text);
  for (std::size_t f = 0; f < 3; ++f) {
    std::snprintf(text, sizeof text, "warnings, %s: %d", function_name(f), s.warnings[f]);
    out.emplace_back(text);
  }
  std::string leads = "curve warnings, time to the curve:";
  for (const double t : s.curve_lead_times) {
    std::snprintf(text, sizeof text, " %.1f s", t);
    leads += text;
  }
  if (s.curve_lead_times.empty()) leads += " none";
  out.push_back(leads);
  std::snprintf(
      text, sizeof text,
      "planner: %d preview manoeuvres, %.1f per simulated second; solve time p99 %.1f ms, "
      "max %.1f ms",
      s.plans, s.planner_rate, s.solve_time_p99 * 1e3, s.solve_time_max * 1e3);
  out.emplace_back(text);
  return out;
}

}  // namespace aras::monitor
