// The preview-manoeuvre OCP's solvers behind one interface. Each solves the problem in the
// shared data from the shared primal-dual point (ocp.hpp) and leaves its result there: Ipopt,
// the reference (preview_nlp.hpp), and the structured interior point (structured_ipm.hpp),
// converged or in real-time iterations. Either warm-starts from what the other left.
#pragma once

#include <IpIpoptApplication.hpp>
#include <chrono>

#include "aras/cw/preview_planner.hpp"
#include "ocp.hpp"
#include "preview_nlp.hpp"
#include "structured_ipm.hpp"

namespace aras::cw::detail {

using Deadline = std::chrono::steady_clock::time_point;

// What a solve made of the problem.
struct OcpSolve {
  bool converged = false;    // the point is the plan
  bool usable = false;       // a capped solve's finite iterate: a start, not a plan
  int iterations = 0;        // [-]
  const char* failure = "";  // why not converged [-]
};

// Where a solve starts from, in the shared point: a guess, or the previous plan shifted onto
// the new road ahead.
struct SolveStart {
  bool warm = false;  // the shifted previous plan [-]
  // How far the road ahead moved under that plan, in node spacings: the planning period over
  // the nodes' spacing in time (on the shipped horizon 0.1-0.125 at 100 Hz, 1-1.25 at 10 Hz)
  // [-] >= 0
  double shift = 0.0;
};

class OcpSolver {
 public:
  virtual ~OcpSolver() = default;
  // From the shared point as `start` says it was made, until `deadline`.
  virtual OcpSolve solve(const SolveStart& start, Deadline deadline) = 0;
};

class IpoptSolver final : public OcpSolver {
 public:
  // `options` (tolerance, iteration cap) must outlive the solver.
  IpoptSolver(const Ipopt::SmartPtr<PreviewNlp>& nlp, const PlannerOptions& options);
  // Ipopt, the reference, resumes any warm start alike, whatever its shift.
  OcpSolve solve(const SolveStart& start, Deadline deadline) override;

 private:
  Ipopt::SmartPtr<PreviewNlp> nlp_;
  // Two instances with fixed strategies: options that shape Ipopt's algorithm (barrier update,
  // initialisation) are read when it is built, not on ReOptimizeTNLP.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> cold_;  // from a guess: adaptive barrier
  Ipopt::SmartPtr<Ipopt::IpoptApplication> warm_;  // from the shifted plan: warm start
  bool cold_used_ = false;  // each has seen the problem once: ReOptimize from then on
  bool warm_used_ = false;
};

class StructuredSolver final : public OcpSolver {
 public:
  // real_time: a warm start takes options.rti_iterations Newton steps and that iterate is the
  // plan; a cold one converges. `data`, `point` and `options` must outlive the solver.
  StructuredSolver(const NlpDimensions& dims, const StageParameters& stage, const NlpData& data,
                   NlpPoint& point, const PlannerOptions& options, bool real_time);
  OcpSolve solve(const SolveStart& start, Deadline deadline) override;

 private:
  StructuredIpm ipm_;
  const NlpData& data_;
  NlpPoint& point_;
  const PlannerOptions& options_;
  bool real_time_;
};

}  // namespace aras::cw::detail
