// aras-eval: the evaluation of recorded rides (paper section 4). Reads one or more recordings of
// aras-record with the project's own MCAP reader and writes into one directory the ride report
// (report.md), a CSV table per figure and list, and the figures drawn from those tables by
// plot/aras_eval_plot.py (Debian's python3-matplotlib): Fig. 6, the preview manoeuvre that raised
// a curve warning, and its g-g diagram; Fig. 7, the sequence of speed plans around it; Fig. 10,
// the rider's mean throttle and longitudinal acceleration around the warning onsets per HMI setup.
//   aras-eval LOG... --output DIR [--onset N] [--no-plots] [--config FILE] [--set KEY=VALUE]...
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "aras/eval/evaluation.hpp"
#include "aras/eval/options.hpp"
#include "aras/eval/report.hpp"
#include "aras/mcap/io.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/config.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/paths.hpp"
#include "ride_log.hpp"

extern char** environ;

namespace {

using aras::runtime::UserError;
namespace eval = aras::eval;

constexpr const char* kUsage =
    "usage: aras-eval LOG... --output DIR [--onset N] [--no-plots] [--config FILE]\n"
    "                 [--set KEY=VALUE]...";

struct Arguments {
  std::vector<std::string> logs, sets;
  std::string output, config_file;
  int onset = 0;  // 0: the config's
  bool plots = true;
};

// The plotting script: the installation's (PREFIX/share/aras) when installed, else the source
// tree's.
std::string plot_script() {
  const std::string prefix = aras::runtime::install_prefix(aras::runtime::this_executable());
  const std::string installed = prefix + "/share/aras/aras_eval_plot.py";
  return !prefix.empty() && std::filesystem::exists(installed) ? installed : ARAS_EVAL_PLOT_SOURCE;
}

void write_file(const std::string& dir, const std::string& name,
                const std::function<void(std::ostream&)>& write) {
  const std::string path = dir + "/" + name;
  std::ofstream out(path);
  if (out) write(out);
  out.close();
  if (!out) throw UserError(path + ": cannot write");
}

// Runs the plotting script on the tables in `dir`; the figures' file names, or throws.
std::vector<std::string> draw(const eval::FigureOptions& options, const std::string& dir) {
  std::string formats;
  for (const std::string& f : options.formats) formats += (formats.empty() ? "" : ",") + f;
  const std::string script = plot_script();
  std::vector<std::string> words{options.python, script, dir, formats};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw UserError("figures.python: cannot run '" + options.python + "'");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("drawing the figures failed (" + script + ", see above)");
  std::vector<std::string> figures;
  for (const char* name :
       {"fig6_preview_manoeuvre", "fig6_gg_diagram", "fig7_speed_plans", "fig10_rider_response"}) {
    for (const std::string& f : options.formats) {
      const std::string file = name + std::string(".") + f;
      if (std::filesystem::exists(dir + "/" + file)) figures.push_back(file);
    }
  }
  return figures;
}

int run(const Arguments& args) {
  const auto config = aras::runtime::ConfigNode::load_file(args.config_file);
  for (const std::string& set : args.sets) config.set(set);
  eval::EvalOptions options = eval::load_eval_options(config);
  config.finish();
  if (args.onset > 0) options.figures.onset = args.onset;

  std::vector<eval::Ride> rides;
  for (const std::string& log : args.logs) {
    const std::string why = aras::runtime::why_unreadable(log);
    if (!why.empty()) throw UserError(log + ": " + why);
    aras::mcap::FileReadable in(log);
    rides.push_back(eval::read_ride(in, log));
    if (!rides.back().read_error.empty())
      std::fprintf(stderr, "aras-eval: warning: %s: read up to where it ends early: %s\n",
                   log.c_str(), rides.back().read_error.c_str());
  }
  std::vector<eval::RideEvaluation> evaluations;
  std::vector<eval::Evaluated> evaluated;
  for (const eval::Ride& ride : rides) evaluations.push_back(eval::evaluate(ride, options));
  for (std::size_t i = 0; i < rides.size(); ++i) evaluated.push_back({rides[i], evaluations[i]});
  const auto responses = eval::rider_responses(rides, evaluations, options.response);
  const eval::FigurePlans figure = eval::figure_plans(rides[0], evaluations[0], options.figures);
  if (figure.ride == nullptr)
    std::fprintf(stderr, "aras-eval: warning: %s has no curve-warning onset %d: no Figs. 6, 7\n",
                 rides[0].file.c_str(), options.figures.onset);

  std::error_code error;
  std::filesystem::create_directories(args.output, error);
  if (error) throw UserError("--output: " + args.output + ": " + error.message());
  const std::string& dir = args.output;
  write_file(dir, "warnings.csv", [&](std::ostream& o) { eval::write_warnings_csv(o, evaluated); });
  write_file(dir, "curves.csv", [&](std::ostream& o) { eval::write_curves_csv(o, evaluated); });
  write_file(dir, "solver.csv", [&](std::ostream& o) { eval::write_solver_csv(o, evaluated); });
  write_file(dir, "deadlines.csv",
             [&](std::ostream& o) { eval::write_deadlines_csv(o, evaluated); });
  write_file(dir, "fig10_rider_response.csv",
             [&](std::ostream& o) { eval::write_response_csv(o, responses); });
  write_file(dir, "fig7_speed_plans.csv",
             [&](std::ostream& o) { eval::write_speed_plans_csv(o, figure); });
  write_file(dir, "fig6_preview_manoeuvre.csv",
             [&](std::ostream& o) { eval::write_preview_manoeuvre_csv(o, figure, options); });
  write_file(dir, "figure_info.csv",
             [&](std::ostream& o) { eval::write_figure_info_csv(o, figure, options); });
  const std::vector<std::string> figures =
      args.plots ? draw(options.figures, dir) : std::vector<std::string>{};
  write_file(dir, "report.md", [&](std::ostream& o) {
    eval::write_report(o, evaluated, responses, figure, figures);
  });

  std::printf("aras-eval: %zu log(s) evaluated into %s\n", rides.size(), dir.c_str());
  for (const eval::Evaluated& r : evaluated) {
    if (!r.ride.truth.empty())
      std::printf("%s: %s\n", r.ride.file.c_str(),
                  eval::curve_warning_verdicts(r.evaluation).c_str());
  }
  for (const eval::RiderResponse& r : responses) {
    std::printf(
        "Fig. 10, %s: %zu onsets, mean throttle %.3f and longitudinal acceleration "
        "%.2f m/s^2 from %.1f to %.1f s after the onset\n",
        r.setup.c_str(), r.events, r.throttle_after, r.accel_after, options.response.response_from,
        options.response.after);
  }
  std::printf("report: %s/report.md\n", dir.c_str());
  for (const std::string& f : figures) std::printf("figure: %s/%s\n", dir.c_str(), f.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const auto app = aras::runtime::make_cli("aras-eval", kUsage);
  app->add_option("logs", args.logs, "recordings of aras-record (MCAP)")
      ->type_name("LOG...")
      ->required();
  app->add_option("--output", args.output, "the directory of the report, tables and figures")
      ->type_name("DIR")
      ->required();
  app->add_option("--onset", args.onset,
                  "Figs. 6 and 7 around this curve-warning onset of the first log (1: the first)")
      ->check(aras::runtime::integer_in(1, 100000));
  app->add_flag(
      "--no-plots", [&](std::int64_t) { args.plots = false; }, "only the report and the tables");
  aras::runtime::add_config_option(*app, args.config_file, "eval/eval.yaml");
  app->add_option("--set", args.sets, "replace a value of the file (KEY: section.key)")
      ->type_name("KEY=VALUE");
  return aras::runtime::run_cli(*app, argc, argv, [&] { return run(args); });
}
