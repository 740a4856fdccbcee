// Scenario reconstruction: the motorcycle's motion and position from its IMU, wheel speeds and
// GNSS receiver, as the planner's initial state (paper Eq. 3) needs it. An extended Kalman filter
// over map-frame position, heading, speed and longitudinal acceleration, yaw rate and its rate,
// roll with its rate and acceleration, and the gyros' biases; propagated and updated at every IMU
// sample, updated by the wheel speeds and by GNSS position and velocity (latency compensated,
// innovation-gated). Roll is observed through the rolled body frame: the gyros split the yaw rate
// into the body's y and z (omega_y = r sin(phi), omega_z = r cos(phi)), and the accelerometers
// see gravity plus the centre of mass's acceleration rotated by phi; or, as an alternative the
// options choose, the kinematic lean of the steady turn as a pseudo-measurement.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include "aras/fusion/options.hpp"
#include "aras/road/geo_projection.hpp"

namespace aras::fusion {

// One sample of each sensor topic, in SI units, stamped on the node's clock [s].
struct ImuSample {
  double time = 0.0;
  double rate[3] = {0, 0, 0};   // body x, y, z angular velocity [rad/s]
  double accel[3] = {0, 0, 0};  // body x, y, z specific force [m/s^2]
  bool rates_valid = true, accel_valid = true;
};
struct WheelSample {
  double time = 0.0;
  double front = 0.0, rear = 0.0;  // peripheral speeds [m/s]
  bool valid = true;
  bool abs_active = false;
  double front_brake_pressure = 0.0;  // [Pa]
  double rear_brake_pressure = 0.0;   // [Pa]
};
struct GnssSample {
  double time = 0.0;
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double speed = 0.0;                // over ground [m/s]
  double course = 0.0;               // clockwise from north [rad]
  double horizontal_accuracy = 1.0;  // one sigma [m]
  bool valid = false;                // a 2D fix or better
};

// The estimate as the bus carries it (VehicleState) plus what health reports.
struct Estimate {
  double time = 0.0;                   // [s]
  double x = 0.0, y = 0.0, yaw = 0.0;  // map frame [m], [rad] in (-pi, pi]
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double speed = 0.0, accel_x = 0.0;       // [m/s], [m/s^2]
  double yaw_rate = 0.0, yaw_accel = 0.0;  // [rad/s], [rad/s^2]
  double roll = 0.0, roll_rate = 0.0;      // [rad], [rad/s]
  double position_std = 0.0, yaw_std = 0.0, speed_std = 0.0, roll_std = 0.0;
  bool valid = false;     // a consistent estimate the planner may use
  bool degraded = false;  // usable, but a sensor is missing (GNSS outage)
  std::string reason;     // why not valid, or degraded; empty when all is well
};

// Normalized innovation squared per sensor, averaged since the last call of take() (health).
struct InnovationStatistics {
  double imu = 0.0, wheels = 0.0, gnss = 0.0;  // mean NIS [-]
  std::uint64_t gnss_rejected = 0;             // fixes refused by the gate, since the start
};

class Estimator {
 public:
  // Indices of the filter state.
  enum : int {
    kX = 0,
    kY,
    kYaw,
    kSpeed,
    kAccel,
    kYawRate,
    kYawAccel,
    kRoll,
    kRollRate,
    kRollAccel,
    kBiasX,
    kBiasY,
    kBiasZ,
    kStates
  };
  using Vector = Eigen::Matrix<double, kStates, 1>;
  using Matrix = Eigen::Matrix<double, kStates, kStates>;

  // `projection` (outlives the estimator; null: GNSS fixes cannot be placed and are ignored)
  // turns latitude/longitude into the map frame.
  Estimator(const FusionOptions& options, const road::GeoProjection* projection);

  void imu(const ImuSample& sample);
  void wheels(const WheelSample& sample);
  void gnss(const GnssSample& sample);

  // The estimate at the last IMU sample.
  const Estimate& estimate() const { return estimate_; }
  InnovationStatistics take_statistics();
  const Vector& state() const { return x_; }
  const Matrix& covariance() const { return p_; }

 private:
  // To `time` [s]; a step of `dt` [s].
  void predict(double time);
  void propagate(double dt);
  // Position, heading and motion unknown again, the gyros' biases kept.
  void forget_motion();
  // A scalar or vector update with innovation `y`, measurement Jacobian `h` and noise `r`;
  // returns the NIS. `gate` > 0 refuses (returns -1) an update whose NIS exceeds it.
  template <int M>
  double update(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kStates>& h,
                const Eigen::Matrix<double, M, M>& r, double gate = 0.0);
  void update_estimate();

  FusionOptions options_;
  const road::GeoProjection* projection_;
  Vector x_ = Vector::Zero();
  Matrix p_ = Matrix::Zero();
  double time_ = -1.0;           // of the state, < 0 before the first IMU sample [s]
  bool position_known_ = false;  // a GNSS fix placed the motorcycle
  bool heading_known_ = false;   // a course at speed (or a fix track) gave the heading
  double last_fix_ = -1.0;       // time of the last accepted GNSS fix [s]
  double silence_ = 0.0;         // the gap that made the filter start again, until placed [s]
  Estimate estimate_;
  InnovationStatistics statistics_;
  double nis_sum_[3] = {0, 0, 0};
  std::uint64_t nis_count_[3] = {0, 0, 0};
};

}  // namespace aras::fusion
