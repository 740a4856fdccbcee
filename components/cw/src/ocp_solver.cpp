#include "ocp_solver.hpp"

#include <IpSolveStatistics.hpp>

namespace aras::cw::detail {

namespace {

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
    ipopt.SetNumericValue("warm_start_bound_push", 1e-6);
    ipopt.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    ipopt.SetStringValue("mu_strategy", "monotone");
    ipopt.SetNumericValue("mu_init", 1e-5);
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

OcpSolve IpoptSolver::solve(bool warm_start, Deadline deadline) {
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

OcpSolve StructuredSolver::solve(bool warm_start, Deadline deadline) {
  const bool real_time = real_time_ && warm_start;
  IpmSettings settings;
  settings.tolerance = options_.tolerance;
  settings.max_iterations = real_time ? options_.rti_iterations : options_.max_iterations;
  // As Ipopt's two applications: a small barrier from the shifted plan, a large one from a guess.
  // Converging from the shifted plan, its point is kept further from the bounds than Ipopt's
  // 1e-6: a rider off the last plan moves the optimum, and from 1e-6 the steps jam against the
  // bounds (cw_planner_benchmark: the p99 of iterations down by a fifth to a third).
  settings.mu_init = warm_start ? 1e-5 : 0.1;
  settings.bound_push = !warm_start ? 1e-2 : real_time ? 1e-6 : 1e-3;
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
