#include "aras/cw/preview_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "ocp_solver.hpp"
#include "own_stack_worker.hpp"
#include "preview_nlp.hpp"

namespace aras::cw {

using detail::kPathConstraints;
using detail::NlpPoint;

namespace {

// Linear interpolation of samples spaced `spacing` apart at distance `d`, clamped at both ends.
double sample_at(const std::vector<double>& samples, double spacing, double d) {
  if (samples.empty()) return 0.0;
  const double position = std::clamp(d / spacing, 0.0, static_cast<double>(samples.size() - 1));
  const auto index = static_cast<std::size_t>(position);
  if (index + 1 >= samples.size()) return samples.back();
  const double fraction = position - static_cast<double>(index);
  return samples[index] + fraction * (samples[index + 1] - samples[index]);
}

// Mean of the same linear interpolation over [from, to] (from < to), exact for it.
double mean_over(const std::vector<double>& samples, double spacing, double from, double to) {
  double area = 0.0;
  double a = from;
  double value_a = sample_at(samples, spacing, a);
  while (a < to) {
    const double b = std::min(to, (std::floor(a / spacing + 1e-9) + 1.0) * spacing);
    const double value_b = sample_at(samples, spacing, b);
    area += 0.5 * (value_a + value_b) * (b - a);
    a = b;
    value_a = value_b;
  }
  return area / (to - from);
}

}  // namespace

struct PreviewPlanner::Impl {
  PlannerOptions options;
  detail::StageParameters stage;
  Ipopt::SmartPtr<detail::PreviewNlp> nlp;     // the problem, its data and point
  std::unique_ptr<detail::IpoptSolver> ipopt;  // the reference, and the others' fallback
  std::unique_ptr<detail::OcpSolver> fast;     // the structured interior point, when chosen
  NlpPoint start;  // a fast solve's starting point, for Ipopt when it falls back

  // A primal-dual point on its grid.
  struct GridPoint {
    NlpPoint point;
    double s0 = 0.0;  // [m]
    double ds = 0.0;  // [m]
    bool valid = false;
  };
  GridPoint last;  // the last converged plan: published, shifted, when a solve fails
  GridPoint warm;  // where the next solve starts: the last plan, or a capped solve's iterate

  PreviewManoeuvre result;
  int unconverged_in_a_row = 0;  // solves since the last converged one [-]
  // Workspace of the comfortable speed profile over the road ahead's samples [m/s].
  std::vector<double> comfortable;

  Impl(const PlannerOptions& o, const VehicleParameters& vehicle, const RiderProfile& rider,
       const FrictionLimits& friction)
      : options(o) {
    stage.vehicle = vehicle;
    stage.rider = rider;
    stage.friction = friction;
    // Steady turn: cost per metre (1 + 2 w c^4) / u with c ~ u^2 is least where 2 w c^4 = 1/7.
    const double use = options.envelope_use;
    stage.weights.envelope = 1.0 / (14.0 * use * use * use * use);
    stage.weights.jerk = options.jerk_weight;
    stage.weights.excess = options.excess_weight;
    stage.weights.adherence = options.adherence_weight;
    stage.weights.lane = options.lane_weight;

    nlp = new detail::PreviewNlp(options.nodes, stage);
    nlp->data().stage = &stage;
    last.point = warm.point = nlp->point();
    result.resize(static_cast<std::size_t>(nlp->dims().nodes));

    ipopt = std::make_unique<detail::IpoptSolver>(nlp, options);
    if (options.solver != OcpSolverKind::kIpopt) {
      fast = std::make_unique<detail::StructuredSolver>(nlp->dims(), stage, nlp->data(),
                                                        nlp->point(), options,
                                                        options.solver == OcpSolverKind::kRti);
      start = nlp->point();
    }
  }

  // The fastest speed at each sample of the road ahead from which the rider can still slow
  // comfortably for everything after it: the comfortable cornering speed of each sample, lowered
  // by comfortable braking towards the slower samples beyond. The road ahead's end asks nothing.
  void comfortable_profile(const RoadAhead& road) {
    const auto& rider = stage.rider;
    comfortable.resize(road.kappa.size());
    // Capped at the planner's top speed: an infinite sample would interpolate to NaN (inf - inf)
    // and make a NaN bound of the terminal speed.
    double next = options.max_speed;
    for (std::size_t i = road.kappa.size(); i-- > 0;) {
      const double curvature = std::abs(road.kappa[i]);
      const double corner =
          curvature > 1e-6 ? std::min(options.max_speed,
                                      std::sqrt(options.envelope_use * rider.ay_max / curvature))
                           : options.max_speed;
      next = std::min(corner, std::sqrt(next * next + 2.0 * rider.ax_brake_max * road.spacing));
      comfortable[i] = next;
    }
  }

  void set_problem(const VehicleState& state, const RoadAhead& road, double ds) {
    auto& data = nlp->data();
    data.ds = ds;
    const int nodes = nlp->dims().nodes;
    const auto& rider = stage.rider;
    const double jx = options.jerk_bound_factor * rider.jx_comfort;
    const double jpsi = options.jerk_bound_factor * rider.jpsi_comfort;
    const double recovery = std::max(options.recovery_time * state.speed, 2.0 * ds);
    const double hold = response_distance(state);

    for (int k = 0; k < nodes; ++k) {
      const double d = k * ds;
      const auto node = static_cast<std::size_t>(k);
      // The road is sampled finer than the nodes: each node takes the mean over its own step, so
      // that a short kink between nodes is neither missed nor magnified.
      const double from = road.offset + std::max(0.0, d - 0.5 * ds);
      const double to = road.offset + std::min((nodes - 1) * ds, d + 0.5 * ds);
      data.kappa[node] = mean_over(road.kappa, road.spacing, from, to);
      double* lo = data.lower.data() + k * kNodeVariables;
      double* hi = data.upper.data() + k * kNodeVariables;
      const double blend = std::min(1.0, d / recovery);  // 0 at the start, 1 after recovery

      lo[kRollRate] = -3.0, hi[kRollRate] = 3.0;
      lo[kRoll] = -options.max_roll, hi[kRoll] = options.max_roll;
      lo[kYawRate] = -kMaxYawRate, hi[kYawRate] = kMaxYawRate;
      lo[kYawAccel] = -10.0, hi[kYawAccel] = 10.0;
      lo[kSpeed] = options.min_speed, hi[kSpeed] = options.max_speed;
      lo[kAccel] = -stage.friction.ax_max, hi[kAccel] = stage.friction.ax_max;
      lo[kHeading] = -options.max_heading, hi[kHeading] = options.max_heading;
      lo[kJerk] = -jx, hi[kJerk] = jx;
      if (d < hold - 1e-9) lo[kJerk] = hi[kJerk] = 0.0;  // still reacting: a_x as it is
      lo[kYawJerk] = -jpsi, hi[kYawJerk] = jpsi;
      lo[kEnvelopeExcess] = 0.0, hi[kEnvelopeExcess] = 10.0;
      lo[kAdherenceExcess] = 0.0, hi[kAdherenceExcess] = 10.0;
      lo[kLaneExcess] = 0.0, hi[kLaneExcess] = options.max_lane_excess;

      double left = sample_at(road.b_left, road.spacing, road.offset + d) - options.lane_margin;
      double right = sample_at(road.b_right, road.spacing, road.offset + d) + options.lane_margin;
      if (right > left) left = right = 0.5 * (left + right);
      // A rider outside the lane margin is led back in over the recovery distance.
      data.lane_right[node] = std::min(right, state.offset + blend * (right - state.offset));
      data.lane_left[node] = std::max(left, state.offset + blend * (left - state.offset));
      lo[kOffset] = data.lane_right[node] - options.max_lane_excess;
      hi[kOffset] = data.lane_left[node] + options.max_lane_excess;
    }

    // Eq. 3: the initial state is the measured one (clamped into the outer bounds), except roll
    // and roll rate, which are soft (NlpData): a biased roll must not make the plan jerk.
    double* lo0 = data.lower.data();
    double* hi0 = data.upper.data();
    for (int i = 0; i < kNodeStates; ++i) {
      if (i == kRoll || i == kRollRate) continue;
      lo0[i] = hi0[i] =
          std::clamp(initial_state(state)[static_cast<std::size_t>(i)], lo0[i], hi0[i]);
    }
    const double roll_std = std::max(state.roll_std, options.min_roll_std);
    data.roll = std::clamp(state.roll, lo0[kRoll], hi0[kRoll]);
    data.roll_rate = std::clamp(state.roll_rate, lo0[kRollRate], hi0[kRollRate]);
    data.roll_weight = options.initial_roll_weight / (roll_std * roll_std);
    data.roll_rate_weight =
        options.initial_roll_weight / (options.roll_rate_std * options.roll_rate_std);

    // Eq. 11: steady motion at the lane centre at the horizon's end (the terminal rows of the NLP
    // make it steady on the road's curvature there), no faster than lets the rider slow
    // comfortably for what the road ahead holds beyond the horizon, or than braking at the
    // adherence limit from the initial speed can reach.
    double* loN = data.lower.data() + (nodes - 1) * kNodeVariables;
    double* hiN = data.upper.data() + (nodes - 1) * kNodeVariables;
    for (const int i : {kRollRate, kAccel, kOffset, kHeading}) loN[i] = hiN[i] = 0.0;
    const double horizon = (nodes - 1) * ds;
    // The steady turn at the end is on the road's mean curvature over the horizon's last
    // terminal_curvature_time: where the road's curvature jumps (an arc straight into a line), the
    // end condition then moves smoothly from plan to plan instead of asking for a jump in roll.
    const double window =
        std::clamp(options.terminal_curvature_time * state.speed, ds, 0.25 * horizon);
    data.kappa[static_cast<std::size_t>(nodes - 1)] =
        mean_over(road.kappa, road.spacing, road.offset + horizon - window, road.offset + horizon);
    comfortable_profile(road);
    const double beyond = sample_at(comfortable, road.spacing, road.offset + horizon);
    const double reachable = std::sqrt(
        std::max(0.0, state.speed * state.speed - 2.0 * 0.9 * stage.friction.ax_max * horizon));
    hiN[kSpeed] = std::clamp(std::max(beyond, reachable + 1.0), loN[kSpeed], hiN[kSpeed]);
  }

  // How far the rider travels keeping its present acceleration before it responds: the response
  // time's, shortened for a braking rider to a quarter of its stopping distance, so that the held
  // braking never takes the plan to a stop [m].
  double response_distance(const VehicleState& state) const {
    const double u = std::max(state.speed, 0.0);
    const double d = options.response_time * u +
                     0.5 * state.accel_x * options.response_time * options.response_time;
    if (state.accel_x >= 0.0) return std::max(0.0, d);
    return std::clamp(d, 0.0, 0.125 * u * u / -state.accel_x);  // a quarter of u^2 / 2 a
  }

  static std::array<double, kNodeStates> initial_state(const VehicleState& state) {
    std::array<double, kNodeStates> x{};
    x[kRollRate] = state.roll_rate, x[kRoll] = state.roll, x[kYawRate] = state.yaw_rate;
    x[kYawAccel] = state.yaw_accel, x[kSpeed] = state.speed, x[kAccel] = state.accel_x;
    x[kOffset] = state.offset, x[kHeading] = state.heading;
    return x;
  }

  // A guess that respects the envelope: the initial speed capped by the comfortable speed
  // profile, steady cornering on each node's curvature (node 0's roll too: it is soft).
  void cold_start(const VehicleState& state, const RoadAhead& road, double ds) {
    auto& x = nlp->point().x;
    const int nodes = nlp->dims().nodes;
    const std::vector<double>& kappa = nlp->data().kappa;
    const double* hi = nlp->data().upper.data();
    for (int k = 0; k < nodes; ++k) {
      const double limit = std::min(sample_at(comfortable, road.spacing, road.offset + k * ds),
                                    hi[k * kNodeVariables + kSpeed]);
      x[static_cast<std::size_t>(k * kNodeVariables + kSpeed)] =
          std::clamp(std::min(state.speed, limit), options.min_speed, options.max_speed);
    }
    for (int k = 0; k < nodes; ++k) {
      double* z = x.data() + k * kNodeVariables;
      const double u = z[kSpeed];
      const double next = k + 1 < nodes ? z[kNodeVariables + kSpeed] : u;
      const double yaw_rate = u * kappa[static_cast<std::size_t>(k)];
      z[kRollRate] = 0.0;
      z[kRoll] = steady_turn_roll(stage.vehicle, u, yaw_rate);
      z[kYawRate] = yaw_rate;
      z[kYawAccel] = 0.0;
      z[kAccel] = k + 1 < nodes ? (next * next - u * u) / (2.0 * ds) : 0.0;
      z[kOffset] = 0.0;
      z[kHeading] = 0.0;
      z[kJerk] = 0.0;
      z[kYawJerk] = 0.0;
      z[kEnvelopeExcess] = 0.0;
      z[kAdherenceExcess] = 0.0;
      z[kLaneExcess] = 0.0;
    }
    nlp->point().has_multipliers = false;
  }

  // `from` moved onto the grid starting at s0 with spacing ds: primal and multipliers, node by
  // node; beyond its end, its last node (steady motion) is repeated.
  void shift(const GridPoint& source, double s0, double ds, NlpPoint& out) const {
    const int nodes = nlp->dims().nodes;
    const int last_node = nodes - 1;
    auto interpolate = [&](const std::vector<double>& from, std::vector<double>& to, int width,
                           int count, int offset) {
      for (int k = 0; k < count; ++k) {
        const double position =
            std::clamp((s0 + k * ds - source.s0) / source.ds, 0.0, static_cast<double>(count - 1));
        const int i0 = std::min(static_cast<int>(position), count - 1);
        const int i1 = std::min(i0 + 1, count - 1);
        const double f = position - i0;
        for (int j = 0; j < width; ++j) {
          const auto a = static_cast<std::size_t>(offset + i0 * width + j);
          const auto b = static_cast<std::size_t>(offset + i1 * width + j);
          to[static_cast<std::size_t>(offset + k * width + j)] = from[a] + f * (from[b] - from[a]);
        }
      }
    };
    interpolate(source.point.x, out.x, kNodeVariables, nodes, 0);
    interpolate(source.point.z_lower, out.z_lower, kNodeVariables, nodes, 0);
    interpolate(source.point.z_upper, out.z_upper, kNodeVariables, nodes, 0);
    interpolate(source.point.lambda, out.lambda, kNodeStates, last_node, 0);
    interpolate(source.point.lambda, out.lambda, kPathConstraints, nodes, kNodeStates * last_node);
    const auto terminal =
        static_cast<std::ptrdiff_t>(kNodeStates * last_node + kPathConstraints * nodes);
    std::copy(source.point.lambda.begin() + terminal, source.point.lambda.end(),
              out.lambda.begin() + terminal);
    out.has_multipliers = true;
  }

  void write_result(const NlpPoint& point, double s0, double ds) {
    const int nodes = nlp->dims().nodes;
    const auto& data = nlp->data();
    double t = 0.0;
    double previous_rate = 0.0;
    for (int k = 0; k < nodes; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const double* z = point.x.data() + k * kNodeVariables;
      const double rate = time_per_metre(z[kSpeed], z[kOffset], z[kHeading], data.kappa[i]);
      if (k > 0) t += 0.5 * ds * (previous_rate + rate);
      previous_rate = rate;
      result.s[i] = s0 + k * ds;
      result.t[i] = t;
      result.u[i] = z[kSpeed];
      result.a_x[i] = z[kAccel];
      result.j_x[i] = z[kJerk];
      result.omega_psi[i] = z[kYawRate];
      result.a_psi[i] = z[kYawAccel];
      result.j_psi[i] = z[kYawJerk];
      result.phi[i] = z[kRoll];
      result.omega_phi[i] = z[kRollRate];
      result.n[i] = z[kOffset];
      result.alpha[i] = z[kHeading];
      result.kappa[i] = data.kappa[i];
      result.envelope_excess[i] = z[kEnvelopeExcess];
      result.adherence_excess[i] = z[kAdherenceExcess];
      result.lane_excess[i] = z[kLaneExcess];
      result.b_left[i] = data.lane_left[i] + options.lane_margin;
      result.b_right[i] = data.lane_right[i] - options.lane_margin;
    }
    result.cost = point.objective;
  }

  // The horizon for `speed` (see PlannerOptions) before the road ahead's length limits it [m].
  double wanted_horizon(double speed) const {
    const double u = std::max(speed, options.min_speed);
    return std::min(std::max(options.min_horizon, options.horizon_time * u),
                    options.max_step_time * u * (nlp->dims().nodes - 1));
  }

  const PreviewManoeuvre& plan(const VehicleState& state, const RoadAhead& road) {
    const auto started = std::chrono::steady_clock::now();
    result.iterations = 0;
    result.failure = "";
    result.solved_by = "";
    const double wanted = wanted_horizon(state.speed);
    const double horizon = std::min(wanted, road.length());
    if (road.kappa.size() < 2 || horizon < 0.5 * wanted ||
        road.b_left.size() != road.kappa.size() || road.b_right.size() != road.kappa.size()) {
      result.failure = "the road ahead is shorter than half the horizon";
      return fail(started);
    }
    const double ds = horizon / (nlp->dims().nodes - 1);
    set_problem(state, road, ds);

    if (unconverged_in_a_row >= options.restart_after) warm.valid = false;
    const bool warm_start = warm.valid;
    detail::SolveStart from;
    from.warm = warm_start;
    if (warm_start) {
      from.shift = std::abs(road.s - warm.s0) / ds;
      shift(warm, road.s, ds, nlp->point());
      const auto measured = initial_state(state);
      const double* lo = nlp->data().lower.data();
      for (int i = 0; i < kNodeStates; ++i) {
        nlp->point().x[static_cast<std::size_t>(i)] =
            i == kRoll || i == kRollRate ? measured[static_cast<std::size_t>(i)] : lo[i];
      }
      // The nodes of the response: their jerk is fixed at 0 where the shifted plan had one.
      const double* hi = nlp->data().upper.data();
      for (int k = 0; k < nlp->dims().nodes; ++k) {
        const auto at = static_cast<std::size_t>(k * kNodeVariables + kJerk);
        if (lo[at] == hi[at]) nlp->point().x[at] = lo[at];
      }
    } else {
      cold_start(state, road, ds);
    }

    const double cap = warm_start ? options.max_solve_time : options.max_cold_solve_time;
    const auto deadline =
        std::isfinite(cap)
            ? started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(cap))
            : std::chrono::steady_clock::time_point::max();
    detail::OcpSolve solve;
    const char* solver = "ipopt";
    if (fast) {
      start = nlp->point();
      const bool real_time = options.solver == OcpSolverKind::kRti && warm_start;
      solve = fast->solve(from, deadline);
      solver = real_time ? "rti" : "fast";
      // A warm start it cannot make progress from (a curvature jump just ahead): its own cold
      // start next, in the time left, before Ipopt.
      if (warm_start && !solve.converged && !solve.usable &&
          std::chrono::steady_clock::now() < deadline) {
        const int warm_iterations = solve.iterations;
        cold_start(state, road, ds);
        solve = fast->solve(detail::SolveStart{}, deadline);
        solve.iterations += warm_iterations;
        if (!solve.converged) nlp->point() = start;  // Ipopt's fallback starts warm
      }
      // Ipopt is the fallback of a fast solve that fails, from the same start, in the time left.
      if (options.ipopt_fallback && !solve.converged &&
          !(solve.usable && std::chrono::steady_clock::now() >= deadline)) {
        nlp->point() = start;
        const int fast_iterations = solve.iterations;
        solve = ipopt->solve(from, deadline);
        solve.iterations += fast_iterations;
        solver = real_time ? "rti, then ipopt" : "fast, then ipopt";
      }
    } else {
      solve = ipopt->solve(from, deadline);
    }
    result.iterations = solve.iterations;
    const bool converged = solve.converged;
    result.solved_by = converged ? solver : "";
    unconverged_in_a_row = converged ? 0 : unconverged_in_a_row + 1;
    if (!converged) result.failure = solve.failure;
    if (converged || solve.usable) {
      // Copy-assigned, so the points' vectors keep their capacity: no allocation per plan.
      warm.point = nlp->point();
      warm.s0 = road.s;
      warm.ds = ds;
      warm.valid = true;
    }
    if (converged) {
      last.point = warm.point;
      last.s0 = warm.s0;
      last.ds = warm.ds;
      last.valid = true;
      write_result(last.point, road.s, ds);
      result.status = PlanStatus::kOk;
    } else if (last.valid) {
      NlpPoint& shifted = nlp->point();
      shift(last, road.s, ds, shifted);
      write_result(shifted, road.s, ds);
      result.status = PlanStatus::kDegraded;
    } else {
      return fail(started);
    }
    result.response_time = time_at(road.s + response_distance(state));
    result.solve_time = seconds_since(started);
    return result;
  }

  // The result's time at lane position `s`, interpolated between its nodes [s].
  double time_at(double s) const {
    const auto after = std::lower_bound(result.s.begin(), result.s.end(), s);
    if (after == result.s.begin()) return 0.0;
    if (after == result.s.end()) return result.t.back();
    const auto i = static_cast<std::size_t>(after - result.s.begin());
    const double f = (s - result.s[i - 1]) / (result.s[i] - result.s[i - 1]);
    return result.t[i - 1] + f * (result.t[i] - result.t[i - 1]);
  }

  const PreviewManoeuvre& fail(std::chrono::steady_clock::time_point started) {
    result.status = PlanStatus::kFailed;
    result.solve_time = seconds_since(started);
    return result;
  }

  static double seconds_since(std::chrono::steady_clock::time_point started) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
};

void PreviewManoeuvre::resize(std::size_t nodes) {
  for (std::vector<double>* values : series()) values->assign(nodes, 0.0);
}

double envelope_use(const RiderProfile& rider, double a_x, double a_y) {
  double sides[kEnvelopeSides];
  envelope_sides(rider, a_x, a_y, sides);
  return std::max(0.0, *std::max_element(sides, sides + kEnvelopeSides));
}

// What the worker's thread gets: the default of an unlimited process, 100 times what the AD needs.
constexpr std::size_t kPlannerStack = std::size_t{8} << 20;  // [B]

PreviewPlanner::PreviewPlanner(const PlannerOptions& options, const VehicleParameters& vehicle,
                               const RiderProfile& rider, const FrictionLimits& friction)
    : worker_(std::make_unique<detail::OwnStackWorker>(kPlannerStack)) {
  worker_->run([&] { impl_ = std::make_unique<Impl>(options, vehicle, rider, friction); });
}

PreviewPlanner::~PreviewPlanner() = default;

const PreviewManoeuvre& PreviewPlanner::plan(const VehicleState& state, const RoadAhead& road) {
  const PreviewManoeuvre* result = nullptr;
  worker_->run([&] { result = &impl_->plan(state, road); });
  return *result;
}

void PreviewPlanner::reset() {
  impl_->last.valid = false;
  impl_->warm.valid = false;
}

void PreviewPlanner::set_max_solve_time(double seconds) { impl_->options.max_solve_time = seconds; }

void PreviewPlanner::remove_time_caps() {
  impl_->options.max_solve_time = std::numeric_limits<double>::infinity();
  impl_->options.max_cold_solve_time = std::numeric_limits<double>::infinity();
}

const PlannerOptions& PreviewPlanner::options() const { return impl_->options; }
const RiderProfile& PreviewPlanner::rider() const { return impl_->stage.rider; }

}  // namespace aras::cw
