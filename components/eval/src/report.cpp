#include "aras/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aras::eval {

namespace {

// Fixed decimals, the same on every machine (no locale, no scientific notation surprises).
std::string num(double value, int decimals = 3) {
  if (!std::isfinite(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// A CSV field: quoted when it holds a separator, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

// A Markdown table cell: no pipe or line break may end it early.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? '/' : c == '\n' ? ' ' : c;
  return out;
}

std::string level_name(WarningLevel level) {
  std::string name = warning::to_string(level);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string metadata(const Ride& ride, const std::string& key) {
  const auto it = ride.metadata.find(key);
  return it == ride.metadata.end() ? "" : it->second;
}

void write_ride_report(std::ostream& out, const Ride& ride, const RideEvaluation& e) {
  out << "\n## " << ride.file << "\n\n";
  out << "- HMI setup: " << ride.setup() << "; scenario: "
      << cell(metadata(ride, "scenario").empty() ? "-" : base_name(metadata(ride, "scenario")))
      << "; rider: "
      << cell(metadata(ride, "rider").empty() ? "the scenario's"
                                              : base_name(metadata(ride, "rider")))
      << "; build: " << cell(metadata(ride, "build").empty() ? "-" : metadata(ride, "build"))
      << "\n";
  out << "- " << num(e.duration, 1) << " s of ride; "
      << (ride.read_error.empty() ? "the log read whole" : "the log ends early: " + ride.read_error)
      << "\n";
  std::uint64_t undecodable = 0;
  for (const TopicCount& t : ride.topics) undecodable += t.undecodable;
  if (undecodable > 0) {
    out << "- samples that did not decode as their topic's type:";
    for (const TopicCount& t : ride.topics)
      if (t.undecodable > 0) out << " " << t.topic << " " << t.undecodable;
    out << "\n";
  }
  const bool truth = !ride.truth.empty();
  if (!truth) out << "- no aras/sim/truth in this log: warnings are not judged\n";

  out << "\n### Warnings per function\n\n"
      << "| function | warnings | reached imminent | needed | false alarms | not judged |\n"
      << "|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t f = 0; f < hmi::kFunctionCount; ++f) {
    std::size_t count = 0, imminent = 0, needed = 0, false_alarms = 0, not_judged = 0;
    for (const WarningEpisode& w : e.episodes) {
      if (static_cast<std::size_t>(w.function) != f) continue;
      ++count;
      imminent += w.max_level == WarningLevel::kImminent;
      needed += w.need == Need::kNeeded;
      false_alarms += w.verdict == Verdict::kFalse;
      not_judged += w.need == Need::kNotJudged;
    }
    if (count == 0) continue;
    out << "| " << hmi::to_string(static_cast<ArasFunction>(f)) << " | " << count << " | "
        << imminent << " | " << needed << " | " << false_alarms << " | " << not_judged << " |\n";
  }

  if (truth) {
    std::size_t beyond = 0;
    for (const RiddenCurve& c : e.curves) beyond += c.beyond_envelope;
    out << "\n### Curves (truth)\n\n"
        << e.curves.size() << " curves ridden, " << beyond
        << " beyond the envelope's lateral limit. " << curve_warning_verdicts(e) << "\n\n"
        << "| curve | from [m] | to [m] | radius [m] | entry speed [m/s] | envelope speed [m/s] "
           "| max lateral use | max envelope use | warnings | first lead time [s] "
           "| braking point passed [m] | lead to braking point [s] | verdict | missed |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
    for (std::size_t i = 0; i < e.curves.size(); ++i) {
      const RiddenCurve& c = e.curves[i];
      double lead = -1.0;
      for (const WarningEpisode& w : e.episodes) {
        if (w.curve == static_cast<int>(i)) {
          lead = w.lead_time;
          break;
        }
      }
      out << "| " << i + 1 << " | " << num(c.start, 1) << " | " << num(c.end, 1) << " | "
          << num(1.0 / std::abs(c.peak_curvature), 0) << " | " << num(c.entry_speed, 1) << " | "
          << num(c.envelope_speed, 1) << " | " << num(c.max_lateral_use, 2) << " | "
          << num(c.max_envelope_use, 2) << " | " << c.warnings << " | "
          << (lead < 0.0 ? "-" : num(lead, 2)) << " | "
          << (c.braking_time < 0.0 ? "-" : num(c.braking_point, 1)) << " | "
          << (std::isnan(c.lead) ? "-" : num(c.lead, 2)) << " | " << to_string(c.verdict) << " | "
          << (c.missed ? "**missed**" : "") << " |\n";
    }
  }

  out << "\n### Warnings\n\n"
      << "| onset [s] | function | level | highest | to event [m] | to event [s] | curve "
         "| lead time [s] | need | demand | to braking point [s] | verdict | reason |\n"
      << "|---:|---|---|---|---:|---:|---:|---:|---|---:|---:|---|---|\n";
  for (const WarningEpisode& w : e.episodes) {
    out << "| " << num(w.onset, 2) << " | " << hmi::to_string(w.function) << " | "
        << level_name(w.onset_level) << " | " << level_name(w.max_level) << " | "
        << (w.distance_to_event < 0.0 ? "-" : num(w.distance_to_event, 1)) << " | "
        << (w.time_to_event < 0.0 ? "-" : num(w.time_to_event, 2)) << " | "
        << (w.curve < 0 ? "-" : std::to_string(w.curve + 1)) << " | "
        << (w.lead_time < 0.0 ? "-" : num(w.lead_time, 2)) << " | " << to_string(w.need) << " | "
        << (w.demand < 0.0 ? "-" : num(w.demand, 2)) << " | "
        << (std::isnan(w.braking_point_lead) ? "-" : num(w.braking_point_lead, 2)) << " | "
        << to_string(w.verdict) << " | " << cell(w.reason) << " |\n";
  }

  const SolverStatistics& s = e.solver;
  out << "\n### Preview planner\n\n";
  if (s.plans == 0) {
    out << "No preview manoeuvre in this log.\n";
  } else {
    out << s.plans << " plans at " << num(s.rate, 1) << " Hz: " << s.ok << " ok, " << s.degraded
        << " degraded, " << s.failed << " failed. Solve time mean " << num(s.solve_mean * 1e3, 1)
        << " ms, p50 " << num(s.solve_p50 * 1e3, 1) << " ms, p95 " << num(s.solve_p95 * 1e3, 1)
        << " ms, p99 " << num(s.solve_p99 * 1e3, 1) << " ms, max " << num(s.solve_max * 1e3, 1)
        << " ms; iterations mean " << num(s.iterations_mean, 1) << ", max " << s.iterations_max
        << "; " << s.over_period << " solves longer than the " << num(s.period * 1e3, 0)
        << " ms planning period.\n";
  }

  out << "\n### Deadline misses per subscription (each component's last health report)\n\n";
  if (ride.deadlines.empty()) {
    out << "No aras/health in this log.\n";
    return;
  }
  out << "| component | topic | samples | deadline misses | stale at the end |\n"
      << "|---|---|---:|---:|---|\n";
  for (const InputDeadlines& d : ride.deadlines) {
    out << "| " << d.component << " | " << d.topic << " | " << d.samples << " | "
        << d.deadline_misses << " | " << (d.stale ? "stale" : "") << " |\n";
  }
}

}  // namespace

std::string curve_warning_verdicts(const RideEvaluation& evaluation) {
  const VerdictCounts n = verdict_counts(evaluation);
  char text[256];
  std::snprintf(text, sizeof text,
                "Curve warnings: %zu (%zu in time, %zu late, %zu early, %zu false, %zu tolerated, "
                "%zu repeated, %zu not judged); curves that needed one: %zu, missed: %zu.",
                n.warnings, n.in_time, n.late, n.early, n.false_alarms, n.tolerated, n.repeats,
                n.not_judged, n.needed, n.missed);
  return text;
}

FigurePlans figure_plans(const Ride& ride, const RideEvaluation& evaluation,
                         const FigureOptions& options) {
  FigurePlans figure;
  int seen = 0;
  for (const WarningEpisode& w : evaluation.episodes) {
    if (w.function != ArasFunction::kCurveWarning || ++seen != options.onset) continue;
    const auto after = std::upper_bound(ride.plans.begin(), ride.plans.end(), w.onset + 1e-6,
                                        [](double t, const PreviewPlan& p) { return t < p.time; });
    if (after == ride.plans.begin()) return figure;
    figure.ride = &ride;
    figure.onset = w.onset;
    figure.level = w.onset_level;
    figure.raising_plan = static_cast<std::size_t>(after - ride.plans.begin()) - 1;
    for (std::size_t i = 0; i < ride.plans.size(); ++i) {
      const double t = ride.plans[i].time - w.onset;
      if (t >= -options.plans_before - 1e-6 && t <= options.plans_after + 1e-6)
        figure.sequence.push_back(i);
    }
    return figure;
  }
  return figure;
}

void write_warnings_csv(std::ostream& out, const std::vector<Evaluated>& rides) {
  out << "log,setup,function,onset,end,onset_level,max_level,distance_to_event,time_to_event,"
         "curve,onset_distance,lead_time,projected_speed,need,reason,demand,braking_point,"
         "braking_point_lead,verdict\n";
  for (const Evaluated& r : rides) {
    for (const WarningEpisode& w : r.evaluation.episodes) {
      out << field(r.ride.file) << "," << field(r.ride.setup()) << "," << hmi::to_string(w.function)
          << "," << num(w.onset) << "," << num(w.end) << "," << level_name(w.onset_level) << ","
          << level_name(w.max_level) << "," << num(w.distance_to_event) << ","
          << num(w.time_to_event) << "," << (w.curve < 0 ? 0 : w.curve + 1) << ","
          << num(w.onset_distance) << "," << num(w.lead_time) << "," << num(w.projected_speed)
          << "," << to_string(w.need) << "," << field(w.reason) << "," << num(w.demand) << ","
          << num(w.braking_point) << "," << num(w.braking_point_lead) << "," << to_string(w.verdict)
          << "\n";
    }
  }
}

void write_curves_csv(std::ostream& out, const std::vector<Evaluated>& rides) {
  out << "log,setup,curve,start,end,apex,peak_curvature,entry_time,exit_time,entry_speed,"
         "envelope_speed,max_lateral_use,max_envelope_use,beyond_envelope,warnings,missed,needed,"
         "braking_time,braking_point,lead,verdict\n";
  for (const Evaluated& r : rides) {
    for (std::size_t i = 0; i < r.evaluation.curves.size(); ++i) {
      const RiddenCurve& c = r.evaluation.curves[i];
      out << field(r.ride.file) << "," << field(r.ride.setup()) << "," << i + 1 << ","
          << num(c.start) << "," << num(c.end) << "," << num(c.apex) << ","
          << num(c.peak_curvature, 6) << "," << num(c.entry_time) << "," << num(c.exit_time) << ","
          << num(c.entry_speed) << "," << num(c.envelope_speed) << "," << num(c.max_lateral_use)
          << "," << num(c.max_envelope_use) << "," << c.beyond_envelope << "," << c.warnings << ","
          << c.missed << "," << c.needed << "," << num(c.braking_time) << ","
          << num(c.braking_point) << "," << num(c.lead) << "," << to_string(c.verdict) << "\n";
    }
  }
}

void write_solver_csv(std::ostream& out, const std::vector<Evaluated>& rides) {
  out << "log,setup,plans,ok,degraded,failed,rate,solve_mean,solve_p50,solve_p95,solve_p99,"
         "solve_max,iterations_mean,iterations_max,period,over_period\n";
  for (const Evaluated& r : rides) {
    const SolverStatistics& s = r.evaluation.solver;
    out << field(r.ride.file) << "," << field(r.ride.setup()) << "," << s.plans << "," << s.ok
        << "," << s.degraded << "," << s.failed << "," << num(s.rate) << "," << num(s.solve_mean, 6)
        << "," << num(s.solve_p50, 6) << "," << num(s.solve_p95, 6) << "," << num(s.solve_p99, 6)
        << "," << num(s.solve_max, 6) << "," << num(s.iterations_mean, 2) << "," << s.iterations_max
        << "," << num(s.period, 6) << "," << s.over_period << "\n";
  }
}

void write_deadlines_csv(std::ostream& out, const std::vector<Evaluated>& rides) {
  out << "log,setup,component,topic,samples,deadline_misses,stale\n";
  for (const Evaluated& r : rides) {
    for (const InputDeadlines& d : r.ride.deadlines) {
      out << field(r.ride.file) << "," << field(r.ride.setup()) << "," << field(d.component) << ","
          << field(d.topic) << "," << d.samples << "," << d.deadline_misses << "," << d.stale
          << "\n";
    }
  }
}

void write_response_csv(std::ostream& out, const std::vector<RiderResponse>& responses) {
  out << "setup,events,time,throttle_mean,throttle_std,accel_mean,accel_std\n";
  for (const RiderResponse& r : responses) {
    for (std::size_t k = 0; k < r.time.size(); ++k) {
      out << field(r.setup) << "," << r.events << "," << num(r.time[k]) << ","
          << num(r.throttle_mean[k], 4) << "," << num(r.throttle_std[k], 4) << ","
          << num(r.accel_mean[k], 4) << "," << num(r.accel_std[k], 4) << "\n";
    }
  }
}

void write_speed_plans_csv(std::ostream& out, const FigurePlans& figure) {
  out << "plan,time_from_onset,raised_the_warning,s,u\n";
  if (figure.ride == nullptr) return;
  for (const std::size_t i : figure.sequence) {
    const PreviewPlan& p = figure.ride->plans[i];
    for (std::size_t k = 0; k < p.s.size() && k < p.u.size(); ++k) {
      out << i << "," << num(p.time - figure.onset) << "," << (i == figure.raising_plan) << ","
          << num(p.s[k]) << "," << num(p.u[k]) << "\n";
    }
  }
}

void write_preview_manoeuvre_csv(std::ostream& out, const FigurePlans& figure,
                                 const EvalOptions& options) {
  out << "s,t,u,a_x,j_x,phi,a_y,envelope_use\n";
  if (figure.ride == nullptr) return;
  const PreviewPlan& p = figure.ride->plans[figure.raising_plan];
  const std::size_t n = std::min({p.s.size(), p.t.size(), p.u.size(), p.a_x.size(), p.j_x.size(),
                                  p.phi.size(), p.omega_psi.size()});
  for (std::size_t k = 0; k < n; ++k) {
    const double a_y = p.u[k] * p.omega_psi[k];  // steady-turn lateral acceleration u * yaw rate
    out << num(p.s[k]) << "," << num(p.t[k]) << "," << num(p.u[k]) << "," << num(p.a_x[k], 4) << ","
        << num(p.j_x[k], 4) << "," << num(p.phi[k], 5) << "," << num(a_y, 4) << ","
        << num(cw::envelope_use(options.rider, p.a_x[k], a_y), 4) << "\n";
  }
}

void write_figure_info_csv(std::ostream& out, const FigurePlans& figure,
                           const EvalOptions& options) {
  out << "key,value\n"
      << "rider," << field(options.rider.name) << "\n"
      << "ax_brake_max," << num(options.rider.ax_brake_max) << "\n"
      << "ax_accel_max," << num(options.rider.ax_accel_max) << "\n"
      << "ay_max," << num(options.rider.ay_max) << "\n"
      << "friction_ax_max," << num(options.friction.ax_max) << "\n"
      << "friction_ay_max," << num(options.friction.ay_max) << "\n";
  if (figure.ride == nullptr) return;
  out << "log," << field(figure.ride->file) << "\n"
      << "setup," << field(figure.ride->setup()) << "\n"
      << "onset," << num(figure.onset) << "\n"
      << "onset_level," << level_name(figure.level) << "\n"
      << "plan_time," << num(figure.ride->plans[figure.raising_plan].time) << "\n";
}

void write_report(std::ostream& out, const std::vector<Evaluated>& rides,
                  const std::vector<RiderResponse>& responses, const FigurePlans& figure,
                  const std::vector<std::string>& figures) {
  out << "# Ride report\n\n" << rides.size() << " log(s).";
  if (figure.ride != nullptr) {
    out << " Figs. 6 and 7: the curve warning raised at " << num(figure.onset, 2) << " s in "
        << figure.ride->file << ".";
  } else {
    out << " Figs. 6 and 7: no curve-warning onset of the one asked for in the first log.";
  }
  out << "\n";
  for (const Evaluated& r : rides) write_ride_report(out, r.ride, r.evaluation);

  out << "\n## Fig. 10: the rider's response to the warnings, per HMI setup\n\n"
      << "| setup | onsets | windows not covered | mean throttle after onset "
         "| mean longitudinal acceleration after onset [m/s^2] |\n"
      << "|---|---:|---:|---:|---:|\n";
  for (const RiderResponse& r : responses) {
    out << "| " << cell(r.setup) << " | " << r.events << " | " << r.incomplete << " | "
        << (r.events == 0 ? "-" : num(r.throttle_after, 3)) << " | "
        << (r.events == 0 ? "-" : num(r.accel_after, 2)) << " |\n";
  }
  if (!figures.empty()) {
    out << "\n## Figures\n\n";
    for (const std::string& f : figures) out << "- " << f << "\n";
  }
}

}  // namespace aras::eval
