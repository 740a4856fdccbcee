#include "aras/ridesim/steering.hpp"

#include <algorithm>
#include <cmath>

namespace aras::ridesim {

namespace {

enum : int { kV = 0, kR, kPhi, kPhiDot, kDelta, kN, kAlpha, kOffsetIntegral };

// Bands the gains are kept per: a speed step and a curvature step small enough that the
// linearisation of one band holds over it.
constexpr double kSpeedBand = 0.5;          // [m/s]
constexpr double kCurvatureBand = 0.001;    // [1/m]
constexpr double kAccelBand = 1.0;          // longitudinal force over mass [m/s^2]
constexpr double kMaxOffsetIntegral = 2.0;  // anti-windup of the offset's integral [m s]

using Matrix = Eigen::Matrix<double, Steering::kStates, Steering::kStates>;

// The lateral and path dynamics on a lane of curvature kappa, for lateral state z and steer
// command `command`, with the longitudinal states (speed, engine torque, brakes, gear) of `base`:
// they move the loads between the wheels, and with them the turn's balance.
Steering::Vector lateral_dynamics(const Plant& plant, const PlantState& base, double kappa,
                                  const Steering::Vector& z, double command) {
  const double u = base.x[kSpeed];
  PlantState state = base;
  state.x[kLateralSpeed] = z[kV];
  state.x[kYawRate] = z[kR];
  state.x[kRoll] = z[kPhi];
  state.x[kRollRate] = z[kPhiDot];
  state.x[kSteer] = z[kDelta];
  RiderControls controls;
  controls.steer = command;
  const PlantOutputs out = plant.evaluate(state, controls);
  Steering::Vector dz;
  dz[kV] = out.derivative[kLateralSpeed];
  dz[kR] = out.derivative[kYawRate];
  dz[kPhi] = out.derivative[kRoll];
  dz[kPhiDot] = out.derivative[kRollRate];
  dz[kDelta] = out.derivative[kSteer];
  dz[kN] = u * std::sin(z[kAlpha]) + z[kV] * std::cos(z[kAlpha]);
  dz[kAlpha] = z[kR] - u * kappa * std::cos(z[kAlpha]) / (1.0 - z[kN] * kappa);
  dz[kOffsetIntegral] = z[kN];
  return dz;
}

}  // namespace

Steering::Steering(const Plant& plant, const SteeringOptions& options)
    : plant_(plant), options_(options) {}

Steering::Vector Steering::steady_turn(const PlantState& base, double curvature,
                                       const Vector* guess) const {
  const double speed = base.x[kSpeed];
  // Newton on (v, phi, delta) for v' = r' = phi'' = 0 at r = u kappa; alpha then cancels the
  // side slip so that the offset stays constant.
  Vector z = Vector::Zero();
  if (guess != nullptr) {
    z = *guess;
  } else {
    z[kPhi] = plant_.steady_lean(speed, curvature);
    z[kDelta] = plant_.parameters().wheelbase * curvature;
  }
  z[kR] = speed * curvature;
  z[kPhiDot] = 0.0;
  const int unknowns[3] = {kV, kPhi, kDelta};
  const int equations[3] = {kV, kR, kPhiDot};
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vector f = lateral_dynamics(plant_, base, curvature, z, z[kDelta]);
    Eigen::Vector3d residual(f[equations[0]], f[equations[1]], f[equations[2]]);
    if (residual.norm() < 1e-9) break;
    Eigen::Matrix3d jacobian;
    for (int j = 0; j < 3; ++j) {
      Vector probe = z;
      const double h = 1e-6;
      probe[unknowns[j]] += h;
      const Vector g = lateral_dynamics(plant_, base, curvature, probe, probe[kDelta]);
      for (int i = 0; i < 3; ++i) jacobian(i, j) = (g[equations[i]] - f[equations[i]]) / h;
    }
    const Eigen::Vector3d step = jacobian.fullPivLu().solve(residual);
    for (int j = 0; j < 3; ++j) z[unknowns[j]] -= step[j];
  }
  z[kAlpha] = -std::atan2(z[kV], speed);
  return z;
}

Steering::Band Steering::solve(const PlantState& base, double curvature) const {
  Band band;
  band.steady = steady_turn(base, curvature);
  const Vector& z0 = band.steady;
  const double u0 = z0[kDelta];
  Matrix a;
  Vector b;
  const Vector f0 = lateral_dynamics(plant_, base, curvature, z0, u0);
  for (int j = 0; j < kStates; ++j) {
    Vector probe = z0;
    const double h = 1e-6;
    probe[j] += h;
    a.col(j) = (lateral_dynamics(plant_, base, curvature, probe, u0) - f0) / h;
  }
  b = (lateral_dynamics(plant_, base, curvature, z0, u0 + 1e-6) - f0) / 1e-6;

  // Zero-order hold over the rider's period (series of the matrix exponential).
  const double dt = options_.period;
  Matrix ad = Matrix::Identity();
  Matrix integral = Matrix::Identity() * dt;  // int_0^dt exp(A t) dt
  Matrix term = Matrix::Identity();
  for (int k = 1; k < 12; ++k) {
    term = term * a * dt / static_cast<double>(k);
    ad += term;
    integral += term * dt / static_cast<double>(k + 1);
  }
  const Vector bd = integral * b;

  Matrix q = Matrix::Zero();
  q(kN, kN) = 1.0 / (options_.offset_tolerance * options_.offset_tolerance);
  q(kAlpha, kAlpha) = 1.0 / (options_.heading_tolerance * options_.heading_tolerance);
  q(kPhiDot, kPhiDot) = 1.0 / (options_.roll_rate_tolerance * options_.roll_rate_tolerance);
  // The offset's integral removes what the linearisation gets wrong in a long turn (load
  // transfer from throttle or brakes, the speed within its band).
  const double integral_tolerance = options_.offset_tolerance * options_.integral_time;
  q(kOffsetIntegral, kOffsetIntegral) = 1.0 / (integral_tolerance * integral_tolerance);
  const double r = 1.0 / (options_.steer_tolerance * options_.steer_tolerance);
  // The discrete Riccati equation by iteration from Q.
  Matrix p = q;
  Gain k = Gain::Zero();
  for (int iteration = 0; iteration < 5000; ++iteration) {
    const double denominator = r + (bd.transpose() * p * bd)(0, 0);
    const Gain next = (bd.transpose() * p * ad) / denominator;
    p = q + ad.transpose() * p * (ad - bd * next);
    p = 0.5 * (p + p.transpose());
    const double change = (next - k).cwiseAbs().maxCoeff();
    k = next;
    if (change < 1e-10 * (1.0 + k.cwiseAbs().maxCoeff())) break;
  }
  band.gain = k;
  return band;
}

const Steering::Band& Steering::band(const PlantState& state, double curvature) {
  // Braking or driving moves load between the wheels and so the steering's authority: a band
  // per longitudinal force too, linearised about the first state met in it.
  const PlantParameters& p = plant_.parameters();
  const double ratio =
      state.gear > 0 ? p.gear_ratios[static_cast<std::size_t>(state.gear - 1)] : 0.0;
  const double longitudinal =
      state.x[kEngineTorque] * ratio * p.driveline_efficiency / p.vehicle.R -
      p.front_brake_gain * state.x[kFrontPressure] - p.rear_brake_gain * state.x[kRearPressure];
  const BandKey key{static_cast<int>(std::lround(state.x[kSpeed] / kSpeedBand)),
                    static_cast<int>(std::lround(curvature / kCurvatureBand)),
                    static_cast<int>(std::lround(longitudinal / (p.vehicle.m * kAccelBand)))};
  const auto found = bands_.find(key);
  if (found != bands_.end()) return found->second;
  PlantState base = state;
  base.x[kSpeed] = std::get<0>(key) * kSpeedBand;
  return bands_.emplace(key, solve(base, std::get<1>(key) * kCurvatureBand)).first->second;
}

double Steering::steer(const PlantState& state, double n, double alpha, double curvature) {
  PlantState base = state;
  base.x[kSpeed] = std::max(state.x[kSpeed], 3.0);
  const Band& b = band(base, curvature);
  // The gain of the band, about the steady turn of this very state and curvature: the band's
  // own turn would be off by up to half a band, a lean error the offset would have to absorb.
  const Vector steady = steady_turn(base, curvature, &b.steady);
  Vector z;
  z[kV] = state.x[kLateralSpeed];
  z[kR] = state.x[kYawRate];
  z[kPhi] = state.x[kRoll];
  z[kPhiDot] = state.x[kRollRate];
  z[kDelta] = state.x[kSteer];
  z[kN] = n;
  z[kAlpha] = alpha;
  offset_integral_ =
      std::clamp(offset_integral_ + n * options_.period, -kMaxOffsetIntegral, kMaxOffsetIntegral);
  z[kOffsetIntegral] = offset_integral_;
  return steady[kDelta] - (b.gain * (z - steady))(0, 0);
}

}  // namespace aras::ridesim
