// The evaluation's outputs as text: one CSV table per figure and per list of the ride report,
// and the report itself (Markdown). Each writer takes a stream, so that tests read buffers and
// the tool writes files (aras-eval names them: report.md, warnings.csv, ...).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "aras/eval/evaluation.hpp"

namespace aras::eval {

// Figs. 6 and 7: the plans around one curve-warning onset of one ride.
struct FigurePlans {
  const Ride* ride = nullptr;                      // nullptr: no ride has the onset asked for
  double onset = 0.0;                              // the onset's time [s]
  WarningLevel level = WarningLevel::kCautionary;  // raised at the onset
  std::size_t raising_plan = 0;       // index into ride->plans: the last plan at the onset (Fig. 6)
  std::vector<std::size_t> sequence;  // Fig. 7's plans, in time order
};

// The `options.onset`-th curve-warning onset of `ride` and its plans; ride == nullptr when the
// ride has fewer onsets or no plan before it.
FigurePlans figure_plans(const Ride& ride, const RideEvaluation& evaluation,
                         const FigureOptions& options);

struct Evaluated {
  const Ride& ride;
  const RideEvaluation& evaluation;
};

// CSV, one header line, comma separated, numbers in SI units as the header names them.
void write_warnings_csv(std::ostream& out, const std::vector<Evaluated>& rides);
void write_curves_csv(std::ostream& out, const std::vector<Evaluated>& rides);
void write_solver_csv(std::ostream& out, const std::vector<Evaluated>& rides);
void write_deadlines_csv(std::ostream& out, const std::vector<Evaluated>& rides);
void write_response_csv(std::ostream& out, const std::vector<RiderResponse>& responses);
void write_speed_plans_csv(std::ostream& out, const FigurePlans& figure);       // Fig. 7
void write_preview_manoeuvre_csv(std::ostream& out, const FigurePlans& figure,  // Fig. 6
                                 const EvalOptions& options);
// What the plots draw besides the data: the envelope and the friction ellipse, the onset.
void write_figure_info_csv(std::ostream& out, const FigurePlans& figure,
                           const EvalOptions& options);

// One line of a ride's curve warnings by verdict and the curves that needed one: "Curve
// warnings: 5 (2 in time, 1 late, 0 early, 2 false, 0 tolerated, 0 repeated, 0 not judged);
// curves that needed one: 4, missed: 1." The report and aras-eval's summary say it.
std::string curve_warning_verdicts(const RideEvaluation& evaluation);

// The ride report: per log, the warnings per function and curve with lead times, false alarms
// and missed warnings against the truth, the solver's figures and the deadline misses per topic;
// then Fig. 10's means per setup. `figures` lists the files drawn, for the reader.
void write_report(std::ostream& out, const std::vector<Evaluated>& rides,
                  const std::vector<RiderResponse>& responses, const FigurePlans& figure,
                  const std::vector<std::string>& figures);

}  // namespace aras::eval
