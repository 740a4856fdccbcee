#include "ocp_solver.hpp"

#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <cmath>

namespace aras::cw::detail {

namespace {

// A warm start from the shifted plan: the barrier parameter it resumes with and how close to its
// bounds the point may stay [-] (Ipopt's warm application, the real-time iterations, and the
// structured solver's converged solves from a plan less than a node behind).
constexpr double kWarmBarrier = 1e-5;
constexpr double kWarmBoundPush = 1e-6;
// The structured solver's converged solves: the point's bound push a fraction of a node behind,
// and both at a node behind or more [-].
constexpr double kNearBoundPush = 1e-3;
constexpr double kFarBarrier = 1e-2;
constexpr double kFarBoundPush = 1e-1;

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_application(const PlannerOptions& options,
                                                          bool warm) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  auto& ipopt = *app->Options();
  ipopt.SetIntegerValue("print_level", 0);
  ipopt.SetStringValue("sb", "yes");
  ipopt.SetStringValue("linear_solver", "mumps");
  ipopt.SetStringValue("hessian_approximation", "exact");
  ipopt.SetNumericValue("tol", options.tolerance);
  ipopt.SetNumericValue("acceptable_tol", 10.0 * options.tolerance);
  ipopt.SetIntegerValue("acceptable_iter", 5);
  ipopt.SetIntegerValue("max_iter", options.max_iterations);
  if (warm) {
    // Close to the solution: primal and multipliers from the shifted plan, a small fixed
    // barrier parameter instead of the adaptive search's extra linear solves.
    ipopt.SetStringValue("warm_start_init_point", "yes");
    ipopt.SetNumericValue("warm_start_bound_push", kWarmBoundPush);
    ipopt.SetNumericValue("warm_start_mult_bound_push", kWarmBoundPush);
    ipopt.SetStringValue("mu_strategy", "monotone");
    ipopt.SetNumericValue("mu_init", kWarmBarrier);
  } else {
    ipopt.SetStringValue("mu_strategy", "adaptive");
  }
  app->Initialize("");  // no ipopt.opt from the working directory: behaviour is config/ only
  return app;
}

const char* failure_text(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Maximum_Iterations_Exceeded:
      return "the solver reached its iteration cap";
    case Ipopt::User_Requested_Stop:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "the solver ran out of time";
    case Ipopt::Infeasible_Problem_Detected:
      return "the solver found the problem locally infeasible";
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
      return "the solver could not make progress";
    default:
      return "the solver failed";
  }
}

}  // namespace

IpoptSolver::IpoptSolver(const Ipopt::SmartPtr<PreviewNlp>& nlp, const PlannerOptions& options)
    : nlp_(nlp), cold_(make_application(options, false)), warm_(make_application(options, true)) {}

OcpSolve IpoptSolver::solve(const SolveStart& start, Deadline deadline) {
  const bool warm_start = start.warm;
  nlp_->reset_solution();
  nlp_->set_deadline(deadline);
  Ipopt::IpoptApplication& app = warm_start ? *warm_ : *cold_;
  bool& used = warm_start ? warm_used_ : cold_used_;
  const Ipopt::SmartPtr<Ipopt::TNLP> problem(GetRawPtr(nlp_));
  const Ipopt::ApplicationReturnStatus status =
      used ? app.ReOptimizeTNLP(problem) : app.OptimizeTNLP(problem);
  used = true;
  OcpSolve solve;
  if (auto stats = app.Statistics(); IsValid(stats)) solve.iterations = stats->IterationCount();
  solve.converged = nlp_->solution_valid() && (status == Ipopt::Solve_Succeeded ||
                                               status == Ipopt::Solved_To_Acceptable_Level);
  solve.usable = nlp_->iterate_usable();
  if (!solve.converged) solve.failure = failure_text(status);
  return solve;
}

StructuredSolver::StructuredSolver(const NlpDimensions& dims, const StageParameters& stage,
                                   const NlpData& data, NlpPoint& point,
                                   const PlannerOptions& options, bool real_time)
    : ipm_(dims, stage), data_(data), point_(point), options_(options), real_time_(real_time) {}

OcpSolve StructuredSolver::solve(const SolveStart& start, Deadline deadline) {
  const bool warm_start = start.warm;
  const bool real_time = real_time_ && warm_start;
  IpmSettings settings;
  settings.tolerance = options_.tolerance;
  settings.max_iterations = real_time ? options_.rti_iterations : options_.max_iterations;
  if (!warm_start) {
    // As Ipopt's cold application: a large barrier from a guess.
    settings.mu_init = 0.1;
    settings.bound_push = 1e-2;
  } else if (real_time) {
    // The real-time iterations step from the shifted plan, as close to it as it lies.
    settings.mu_init = kWarmBarrier;
    settings.bound_push = kWarmBoundPush;
  } else {
    // Converging from the shifted plan, the barrier it resumes with grows with how far the road
    // moved under it. A plan a tenth of a node behind (100 Hz) is nearly the optimum: a small
    // barrier, and a point further from its bounds than Ipopt's, from which a rider off the
    // last plan's steps jam against them. A plan a node or more behind (10 Hz) has its active
    // set to move node by node along the horizon: from a small barrier the fraction to the
    // boundary cuts its steps to a few percent at the path constraints, for up to 70
    // iterations; a larger barrier and push re-centre it first (cw_planner_benchmark, past
    // adherence at 10 Hz: 70 to 26 iterations at worst), where at 100 Hz they would multiply
    // the iterations by five. Between the two, both are interpolated geometrically.
    const double far = std::clamp(start.shift, 0.0, 1.0);
    settings.mu_init = kWarmBarrier * std::pow(kFarBarrier / kWarmBarrier, far);
    settings.bound_push = kNearBoundPush * std::pow(kFarBoundPush / kNearBoundPush, far);
  }
  settings.deadline = deadline;
  const IpmReport report = ipm_.solve(data_, point_, settings);
  OcpSolve solve;
  solve.iterations = report.iterations;
  // Real time: the iterate after its steps is the plan, converged or not.
  const bool stepped =
      report.outcome == IpmOutcome::kCapped && report.iterations >= settings.max_iterations;
  solve.converged = report.outcome == IpmOutcome::kConverged || (real_time && stepped);
  solve.usable = report.outcome == IpmOutcome::kCapped;
  solve.failure = solve.converged ? "" : report.failure;
  return solve;
}

}  // namespace aras::cw::detail
