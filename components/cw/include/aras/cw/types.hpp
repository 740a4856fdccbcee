// Plain data the curve-warning core exchanges with its node: no DDS here. Conventions are the
// bus's: SI units, ISO 8855 (z up), so in a left curve kappa > 0, yaw rate > 0 and roll < 0.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aras::cw {

// The planner's initial condition (paper Eq. 3), from aras/state/vehicle and aras/road/ahead.
struct VehicleState {
  double speed = 0.0;      // u [m/s]
  double accel_x = 0.0;    // a_x [m/s^2]
  double yaw_rate = 0.0;   // omega_psi, + turning left [rad/s]
  double yaw_accel = 0.0;  // a_psi [rad/s^2]
  double roll = 0.0;       // phi, + leaning right [rad]
  double roll_rate = 0.0;  // omega_phi [rad/s]
  double roll_std = 0.0;   // fusion's one-sigma roll uncertainty, 0 when it gives none [rad]
  double offset = 0.0;     // n, from the driven lane's centre, + left [m]
  double heading = 0.0;    // alpha, relative to the lane direction, + left [rad]
};

// The driven lane ahead: sample i lies i * spacing metres along the lane centre from `s`.
struct RoadAhead {
  double s = 0.0;        // arc length of the vehicle along the lane centre [m]
  double spacing = 1.0;  // between samples [m] > 0
  // How far the vehicle is past the first sample: the road ahead was matched from an older
  // position than the state planned from [m] >= 0.
  double offset = 0.0;
  std::vector<double> kappa;             // lane centre curvature, + left [1/m]
  std::vector<double> b_left;            // lane centre to the usable left border, > 0 [m]
  std::vector<double> b_right;           // lane centre to the usable right border, < 0 [m]
  double distance_to_next_curve = -1.0;  // to the next curve start, -1 if none ahead [m]

  // Road ahead of the vehicle [m].
  double length() const {
    return kappa.empty() ? 0.0 : spacing * static_cast<double>(kappa.size() - 1) - offset;
  }
};

enum class PlanStatus {
  kOk,        // solved within its caps
  kDegraded,  // the solver failed or overran: last valid plan shifted to the new s
  kFailed,    // no valid plan at all
};

// The safe-optimal preview manoeuvre on its nodes (all vectors of the same length).
struct PreviewManoeuvre {
  PlanStatus status = PlanStatus::kFailed;
  // Why the solve did not converge (a degraded or failed plan), empty when it did [-].
  const char* failure = "";
  double solve_time = 0.0;  // wall time of the solve [s]
  int iterations = 0;       // solver iterations, of every solver tried [-]
  // Which solver's plan it is: "ipopt", "fast", "rti" (real-time iterations), or Ipopt's after
  // one of those failed ("fast, then ipopt", "rti, then ipopt"); empty when none converged [-].
  const char* solved_by = "";
  double cost = 0.0;  // objective [s]-equivalent [-]
  // How long the plan's start keeps the present longitudinal acceleration (j_x = 0): the rider's
  // response time, PlannerOptions::response_time; the rider's first action comes after it [s].
  double response_time = 0.0;
  std::vector<double> s;          // arc length along the lane centre, s[0] = plan start [m]
  std::vector<double> t;          // time from the plan start [s]
  std::vector<double> u;          // speed [m/s]
  std::vector<double> a_x;        // longitudinal acceleration [m/s^2]
  std::vector<double> j_x;        // longitudinal jerk [m/s^3]
  std::vector<double> omega_psi;  // yaw rate [rad/s]
  std::vector<double> a_psi;      // yaw acceleration [rad/s^2]
  std::vector<double> j_psi;      // yaw jerk [rad/s^3]
  std::vector<double> phi;        // roll, + right [rad]
  std::vector<double> omega_phi;  // roll rate [rad/s]
  std::vector<double> n;          // lateral offset, + left [m]
  std::vector<double> alpha;      // relative heading, + left [rad]
  std::vector<double> kappa;      // lane curvature used [1/m]
  std::vector<double> b_left;     // lane limit used, left [m]
  std::vector<double> b_right;    // lane limit used, right [m]
  // Beyond the capability envelope, in envelope units: 0 while the rider can still be
  // comfortable, > 0 when the plan must be harsher than the rider's envelope [-].
  std::vector<double> envelope_excess;
  // Beyond the friction ellipse (Eq. 9): its left side minus 1, 0 inside adherence [-].
  std::vector<double> adherence_excess;
  // Past the lane limits (Eq. 10, the lane margin included), 0 inside [m].
  std::vector<double> lane_excess;

  std::size_t size() const { return s.size(); }
  void resize(std::size_t nodes);
  // Every per-node series above, in their order: for code that treats them all alike.
  static constexpr std::size_t kSeries = 18;
  std::array<std::vector<double>*, kSeries> series() {
    return all_series<std::vector<double>>(*this);
  }
  std::array<const std::vector<double>*, kSeries> series() const {
    return all_series<const std::vector<double>>(*this);
  }

 private:
  template <class Vector, class Self>
  static std::array<Vector*, kSeries> all_series(Self& m) {
    return {&m.s,
            &m.t,
            &m.u,
            &m.a_x,
            &m.j_x,
            &m.omega_psi,
            &m.a_psi,
            &m.j_psi,
            &m.phi,
            &m.omega_phi,
            &m.n,
            &m.alpha,
            &m.kappa,
            &m.b_left,
            &m.b_right,
            &m.envelope_excess,
            &m.adherence_excess,
            &m.lane_excess};
  }
};

}  // namespace aras::cw
