// The rider's hands: the steering that keeps the motorcycle on the lane. A motorcycle without a
// rider falls over (the plant has no trail or steering-head dynamics to make it self-stable), and
// its lean answers the steer the wrong way first (countersteering), so hand-tuned loops that work
// at one speed fail at another. The rider is therefore an optimal regulator, as preview-rider
// models in the motorcycle literature are: the plant is linearised about the steady turn it
// should ride (speed, the lane's curvature ahead, braking or driving), a discrete LQR gain is
// solved for it and kept per band of the three, and the steer is the steady turn's plus the gain
// times the deviation of [v, r, phi, phi', delta, n, alpha, integral of n] from that turn.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <tuple>

#include "aras/ridesim/plant.hpp"

namespace aras::ridesim {

struct SteeringOptions {
  double offset_tolerance = 0.3;     // lateral offset from the lane centre the cost weighs as 1 [m]
  double heading_tolerance = 0.05;   // heading error weighed as 1 [rad]
  double roll_rate_tolerance = 0.5;  // roll rate weighed as 1 [rad/s]
  double steer_tolerance = 0.01;     // steer command weighed as 1 [rad]
  double integral_time = 2.0;        // the offset's integral weighs as the offset over this [s]
  double period = 0.01;              // the rider's control period [s]
};

class Steering {
 public:
  static constexpr int kStates = 8;  // v, r, phi, phi', delta, n, alpha, integral of n
  using Vector = Eigen::Matrix<double, kStates, 1>;
  using Gain = Eigen::Matrix<double, 1, kStates>;

  Steering(const Plant& plant, const SteeringOptions& options);

  // The steer command [rad] for the plant's state, its offset `n` and heading `alpha` relative to
  // the lane, and the curvature `curvature` [1/m] of the turn to ride.
  double steer(const PlantState& state, double n, double alpha, double curvature);

  // The steady turn of `curvature` with the longitudinal state (speed, engine, brakes) of
  // `base`: lateral states and steer (n = 0), by Newton from `guess` (a nearby turn) or from the
  // ideal lean.
  Vector steady_turn(const PlantState& base, double curvature, const Vector* guess = nullptr) const;

 private:
  struct Band {
    Vector steady;
    Gain gain;
  };
  // Speed, curvature and longitudinal force bands.
  using BandKey = std::tuple<int, int, int>;
  const Band& band(const PlantState& state, double curvature);
  Band solve(const PlantState& base, double curvature) const;

  const Plant& plant_;
  SteeringOptions options_;
  std::map<BandKey, Band> bands_;
  double offset_integral_ = 0.0;  // [m s]
};

}  // namespace aras::ridesim
