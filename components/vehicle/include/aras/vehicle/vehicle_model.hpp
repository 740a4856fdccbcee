// The rolling-wheel motorcycle model of the paper (Eqs. 6-8), written in the space domain: the
// independent variable is s, the arc length along the driven lane's centre line, as the paper's
// solver does. Templated on the scalar so that exact derivatives come from automatic
// differentiation.
//
// Curvilinear coordinates (Eq. 8 in its standard form; the paper prints the denominator as
// n kappa - 1, negative at n = 0): n is the lateral offset from the lane centre, positive left;
// alpha the heading relative to the lane direction, positive left; kappa(s) the curvature of the
// lane centre, positive turning left.
//   ds/dt = u cos(alpha) / (1 - n kappa),  dn/dt = u sin(alpha),  dalpha/dt = omega_psi - kappa
#pragma once

#include <cmath>

namespace aras::vehicle {

// The variables of one node: the 8 states the space-domain model integrates (the 9th state of the
// paper, s, is the independent variable here) followed by the 2 inputs. A planner that needs more
// per node (the curve warning's envelope slack) appends them after these.
enum NodeVariable : int {
  kRollRate = 0,  // omega_phi [rad/s]
  kRoll,          // phi, + right [rad]
  kYawRate,       // omega_psi, + left [rad/s]
  kYawAccel,      // a_psi [rad/s^2]
  kSpeed,         // u [m/s]
  kAccel,         // a_x [m/s^2]
  kOffset,        // n, + left [m]
  kHeading,       // alpha, + left [rad]
  kJerk,          // input j_x [m/s^3]
  kYawJerk,       // input j_psi [rad/s^3]
};
inline constexpr int kNodeStates = 8;
inline constexpr int kNodeInputs = 2;
inline constexpr int kModelVariables = kNodeStates + kNodeInputs;

// Sport-tourer with rider (issue defaults); Fig. 2 of the paper names them.
struct VehicleParameters {
  double m = 270.0;     // vehicle and rider mass [kg] > 0
  double h = 0.64;      // centre of mass height [m] > 0
  double rho_x = 0.36;  // roll radius of gyration [m] > 0
  double R = 0.30;      // wheel rolling radius [m] > 0
  double r = 0.07;      // tyre cross-section radius [m] >= 0
  double I_W = 1.4;     // spin inertia of the wheels [kg m^2] >= 0
  double g = 9.81;      // gravity [m/s^2] > 0
};

// Eq. 6, the roll acceleration. The paper writes it z-down, where roll and yaw rate share their
// sign in a steady turn (tan phi ~ u omega_psi / g). ISO 8855 is z-up with roll positive to the
// right, so a left turn has omega_psi > 0 and phi < 0: the yaw rate changes sign at this boundary
// and nowhere else.
template <class T>
T roll_acceleration(const VehicleParameters& p, const T& roll_rate, const T& roll,
                    const T& yaw_rate_iso, const T& speed) {
  using std::cos;
  using std::sin;
  const T w = -yaw_rate_iso;  // the paper's (z-down) yaw rate
  const T sin_phi = sin(roll);
  const T cos_phi = cos(roll);
  const T inertia = p.rho_x * p.rho_x + p.h * p.h + p.r * p.h * cos_phi;
  const T gravity_centripetal =
      p.h * (p.g * sin_phi - w * speed * cos_phi + w * w * p.h * sin_phi * cos_phi);
  const T gyroscopic = (p.I_W / p.m) * w * cos_phi * (w * sin_phi - speed / p.R);
  const T tyre_section = p.r * (p.h * (roll_rate * roll_rate + w * w) * sin_phi - w * speed);
  return (gravity_centripetal + gyroscopic + tyre_section) / inertia;
}

// dt/ds: time spent per metre of lane centre.
template <class T>
T time_per_metre(const T& speed, const T& offset, const T& heading, double kappa) {
  using std::cos;
  return (1.0 - offset * kappa) / (speed * cos(heading));
}

// The state's rate of change in time, dx/dt (8 values), at node variables z (the first
// kModelVariables are read), with the heading's taken against a lane that does not turn: the
// lane's own turning is a rate per metre, -kappa, that space_dynamics adds. Apart so that a
// solver can differentiate the product dt/ds * dx/dt as one (its Hessian by parts).
template <class T>
void time_dynamics(const VehicleParameters& p, const T* z, T* dx_dt) {
  using std::sin;
  dx_dt[kRollRate] = roll_acceleration(p, z[kRollRate], z[kRoll], z[kYawRate], z[kSpeed]);
  dx_dt[kRoll] = z[kRollRate];
  dx_dt[kYawRate] = z[kYawAccel];
  dx_dt[kYawAccel] = z[kYawJerk];
  dx_dt[kSpeed] = z[kAccel];
  dx_dt[kAccel] = z[kJerk];
  dx_dt[kOffset] = z[kSpeed] * sin(z[kHeading]);
  dx_dt[kHeading] = z[kYawRate];
}

// The space-domain state derivative dx/ds (8 values) at node variables z (the first kModelVariables
// are read).
template <class T>
void space_dynamics(const VehicleParameters& p, const T* z, double kappa, T* dx_ds) {
  const T dt_ds = time_per_metre(z[kSpeed], z[kOffset], z[kHeading], kappa);
  time_dynamics(p, z, dx_ds);
  for (int i = 0; i < kNodeStates; ++i) dx_ds[i] = dt_ds * dx_ds[i];
  dx_ds[kHeading] = dx_ds[kHeading] - kappa;
}

// Steady turn on curvature kappa at speed u: yaw rate and the roll that balances it (Eq. 6 with
// all rates and accelerations zero), by Newton iteration from the ideal tan(phi) = -u w / g.
double steady_turn_roll(const VehicleParameters& p, double speed, double yaw_rate);

}  // namespace aras::vehicle
