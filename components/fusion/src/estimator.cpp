#include "aras/fusion/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aras::fusion {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStandstill = 0.1;      // both wheels slower: standing still [m/s]
constexpr double kBrakedPressure = 2e5;  // a brake circuit above this brakes its wheel [Pa]
constexpr double kSideSlipSpeed = 0.3;   // lateral speed the position model leaves out [m/s]
constexpr double kLeanTransientTime =
    0.5;  // roll rate times this is the kinematic lean's error [s]

double wrap(double angle) { return std::remainder(angle, 2.0 * kPi); }

// The IMU's specific force at state x (components/ridesim's sensors are the same physics): the
// centre of mass's acceleration (the turn's u r, and its own motion as the motorcycle rolls about
// the crown circle h - r below it) minus gravity, rotated by the roll.
Eigen::Vector2d specific_force(const Estimator::Vector& x, double arm, double g) {
  const double phi = x[Estimator::kRoll], w = x[Estimator::kRollRate];
  const double alpha = x[Estimator::kRollAccel];
  const double s = std::sin(phi), c = std::cos(phi);
  const double lateral =
      x[Estimator::kSpeed] * x[Estimator::kYawRate] - arm * (alpha * c - w * w * s);
  const double up = g - arm * (alpha * s + w * w * c);
  return {c * lateral + s * up, -s * lateral + c * up};
}

}  // namespace

Estimator::Estimator(const FusionOptions& options, const road::GeoProjection* projection)
    : options_(options), projection_(projection) {
  constexpr double kBiasStd = 0.01;  // [rad/s]
  for (int i = kBiasX; i <= kBiasZ; ++i) p_(i, i) = kBiasStd * kBiasStd;
  forget_motion();
  estimate_.reason = "no IMU sample yet";
}

// The first fix places the motorcycle, the first course orients it. The gyros' biases are the
// sensor's, not the motion's: they are kept.
void Estimator::forget_motion() {
  constexpr double kInitialStd[kBiasX] = {1e3, 1e3, kPi, 10.0, 3.0, 0.5, 1.0, 0.2, 0.5, 5.0};
  x_.head<kBiasX>().setZero();
  p_.topRows<kBiasX>().setZero();
  p_.leftCols<kBiasX>().setZero();
  for (int i = 0; i < kBiasX; ++i) p_(i, i) = kInitialStd[i] * kInitialStd[i];
  position_known_ = heading_known_ = false;
  last_fix_ = -1.0;
}

void Estimator::predict(double time) {
  if (time_ < 0.0) {
    time_ = time;
    return;
  }
  // A sample older than the state is applied to it as it is: at most a sample period late.
  if (time <= time_) return;
  // No sample applied for so long (the gateway or the bus gone): carried across by the model, a
  // gap of 3 s or more can leave the estimate tens of metres off, its heading so wrong that
  // every later fix is refused, so the estimate starts again from the next fix and course.
  if (time - time_ > options_.restart_after) {
    silence_ = time - time_;
    forget_motion();
    time_ = time;
    return;
  }
  // A gap (lost IMU frames: the wheels and GNSS carry on) is integrated in short steps.
  const int steps = static_cast<int>(std::ceil((time - time_) / options_.max_prediction_step));
  const double dt = (time - time_) / steps;
  for (int i = 0; i < steps; ++i) propagate(dt);
  time_ = time;
}

void Estimator::propagate(double dt) {
  const double yaw = x_[kYaw], u = x_[kSpeed];
  Matrix f = Matrix::Identity();
  f(kX, kYaw) = -u * std::sin(yaw) * dt;
  f(kX, kSpeed) = std::cos(yaw) * dt;
  f(kY, kYaw) = u * std::cos(yaw) * dt;
  f(kY, kSpeed) = std::sin(yaw) * dt;
  f(kYaw, kYawRate) = dt;
  f(kSpeed, kAccel) = dt;
  f(kYawRate, kYawAccel) = dt;
  f(kRoll, kRollRate) = dt;
  f(kRoll, kRollAccel) = 0.5 * dt * dt;
  f(kRollRate, kRollAccel) = dt;

  x_[kX] += u * std::cos(yaw) * dt;
  x_[kY] += u * std::sin(yaw) * dt;
  x_[kYaw] = wrap(yaw + x_[kYawRate] * dt);
  x_[kSpeed] = std::max(0.0, u + x_[kAccel] * dt);
  x_[kYawRate] += x_[kYawAccel] * dt;
  x_[kRoll] += x_[kRollRate] * dt + 0.5 * x_[kRollAccel] * dt * dt;
  x_[kRollRate] += x_[kRollAccel] * dt;

  // White jerk into (speed, accel) and (yaw rate, yaw accel), white roll jerk into the roll
  // triple: the discrete covariances of integrated white noise.
  Matrix q = Matrix::Zero();
  const auto pair = [&](int a, int b, double density) {
    q(a, a) += density * dt * dt * dt / 3.0;
    q(a, b) += density * dt * dt / 2.0;
    q(b, a) += density * dt * dt / 2.0;
    q(b, b) += density * dt;
  };
  pair(kSpeed, kAccel, options_.jerk_noise * options_.jerk_noise);
  pair(kYawRate, kYawAccel, options_.yaw_jerk_noise * options_.yaw_jerk_noise);
  const double r = options_.roll_jerk_noise * options_.roll_jerk_noise;
  const double d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
  const int roll[3] = {kRoll, kRollRate, kRollAccel};
  const double block[3][3] = {
      {d5 / 20, d4 / 8, d3 / 6}, {d4 / 8, d3 / 3, d2 / 2}, {d3 / 6, d2 / 2, dt}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q(roll[i], roll[j]) += r * block[i][j];
  const double slip = kSideSlipSpeed * kSideSlipSpeed * dt;
  q(kX, kX) += slip;
  q(kY, kY) += slip;
  const double bias = options_.gyro_bias_walk * options_.gyro_bias_walk * dt;
  for (int i = kBiasX; i <= kBiasZ; ++i) q(i, i) += bias;
  p_ = f * p_ * f.transpose() + q;
}

template <int M>
double Estimator::update(const Eigen::Matrix<double, M, 1>& y,
                         const Eigen::Matrix<double, M, kStates>& h,
                         const Eigen::Matrix<double, M, M>& r, double gate) {
  const Eigen::Matrix<double, M, M> s = h * p_ * h.transpose() + r;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(s);
  const double nis = y.dot(llt.solve(y));
  if (gate > 0.0 && nis > gate) return -1.0;
  const Eigen::Matrix<double, kStates, M> k =
      p_ * h.transpose() * llt.solve(Eigen::Matrix<double, M, M>::Identity());
  x_ += k * y;
  x_[kYaw] = wrap(x_[kYaw]);
  x_[kSpeed] = std::max(0.0, x_[kSpeed]);
  // Joseph form: stays symmetric and positive through many updates.
  const Matrix i_kh = Matrix::Identity() - k * h;
  p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose();
  return nis;
}

void Estimator::imu(const ImuSample& sample) {
  predict(sample.time);
  double nis = 0.0;
  int updates = 0;
  if (sample.rates_valid) {
    const double phi = x_[kRoll], r = x_[kYawRate];
    Eigen::Matrix<double, 3, 1> y;
    y << sample.rate[0] - (x_[kRollRate] + x_[kBiasX]),
        sample.rate[1] - (r * std::sin(phi) + x_[kBiasY]),
        sample.rate[2] - (r * std::cos(phi) + x_[kBiasZ]);
    Eigen::Matrix<double, 3, kStates> h = Eigen::Matrix<double, 3, kStates>::Zero();
    h(0, kRollRate) = 1.0;
    h(0, kBiasX) = 1.0;
    h(1, kYawRate) = std::sin(phi);
    h(1, kRoll) = r * std::cos(phi);
    h(1, kBiasY) = 1.0;
    h(2, kYawRate) = std::cos(phi);
    h(2, kRoll) = -r * std::sin(phi);
    h(2, kBiasZ) = 1.0;
    const Eigen::Matrix3d noise =
        Eigen::Matrix3d::Identity() * options_.gyro_noise * options_.gyro_noise;
    nis += update<3>(y, h, noise);
    ++updates;
  }
  if (sample.accel_valid) {
    // Longitudinal: the specific force along x is the acceleration (the side slip's v r and the
    // pitch are left to the noise).
    Eigen::Matrix<double, 1, 1> y;
    y << sample.accel[0] - x_[kAccel];
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(0, kAccel) = 1.0;
    Eigen::Matrix<double, 1, 1> noise;
    noise << options_.accel_noise * options_.accel_noise;
    nis += update<1>(y, h, noise);
    ++updates;
  }
  const bool accelerometer = options_.roll_aiding != RollAiding::kKinematicLean;
  const bool kinematic = options_.roll_aiding != RollAiding::kAccelerometer;
  if (sample.accel_valid && accelerometer) {
    const double arm = options_.vehicle.h - options_.vehicle.r;
    const Eigen::Vector2d predicted = specific_force(x_, arm, options_.vehicle.g);
    Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
    for (const int i : {kSpeed, kYawRate, kRoll, kRollRate, kRollAccel}) {
      Vector probe = x_;
      const double step = 1e-6;
      probe[i] += step;
      h.col(i) = (specific_force(probe, arm, options_.vehicle.g) - predicted) / step;
    }
    const Eigen::Vector2d y(sample.accel[1] - predicted[0], sample.accel[2] - predicted[1]);
    const Eigen::Matrix2d noise =
        Eigen::Matrix2d::Identity() * options_.accel_noise * options_.accel_noise;
    nis += update<2>(y, h, noise);
    ++updates;
  }
  if (kinematic && x_[kSpeed] > options_.min_course_speed) {
    // The lean of the steady turn at this speed and yaw rate, believed less while rolling.
    const double lean = vehicle::steady_turn_roll(options_.vehicle, x_[kSpeed], x_[kYawRate]);
    const double transient = kLeanTransientTime * x_[kRollRate];
    Eigen::Matrix<double, 1, 1> y, noise;
    y << lean - x_[kRoll];
    noise << options_.kinematic_lean_noise * options_.kinematic_lean_noise + transient * transient;
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(0, kRoll) = 1.0;
    nis += update<1>(y, h, noise);
    ++updates;
  }
  if (updates > 0) {
    nis_sum_[0] += nis;
    ++nis_count_[0];
  }
  update_estimate();
}

void Estimator::wheels(const WheelSample& sample) {
  if (!sample.valid) return;
  predict(sample.time);
  Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
  h(0, kSpeed) = 1.0;
  Eigen::Matrix<double, 1, 1> y, noise;
  double nis = 0.0;
  const bool front_braked = sample.abs_active || sample.front_brake_pressure > kBrakedPressure;
  const bool rear_braked = sample.abs_active || sample.rear_brake_pressure > kBrakedPressure;
  const double rear_sigma =
      rear_braked ? options_.braking_wheel_noise : options_.driven_wheel_noise;
  y << sample.rear - x_[kSpeed];
  noise << rear_sigma * rear_sigma;
  nis += update<1>(y, h, noise);
  const double front_sigma =
      front_braked ? options_.braking_wheel_noise : options_.wheel_speed_noise;
  y << sample.front - x_[kSpeed];
  noise << front_sigma * front_sigma;
  nis += update<1>(y, h, noise);
  if (sample.front < kStandstill && sample.rear < kStandstill) {
    // Standing still: no yaw, no acceleration; the gyros' biases show as they are.
    Eigen::Matrix<double, 3, kStates> zero = Eigen::Matrix<double, 3, kStates>::Zero();
    zero(0, kYawRate) = 1.0;
    zero(1, kYawAccel) = 1.0;
    zero(2, kAccel) = 1.0;
    const Eigen::Vector3d innovation(-x_[kYawRate], -x_[kYawAccel], -x_[kAccel]);
    const Eigen::Matrix3d tight = Eigen::Matrix3d::Identity() * 1e-6;
    update<3>(innovation, zero, tight);
  }
  nis_sum_[1] += nis;
  ++nis_count_[1];
}

void Estimator::gnss(const GnssSample& sample) {
  if (!sample.valid || projection_ == nullptr || time_ < 0.0) return;
  double mx = 0.0, my = 0.0;
  if (!projection_->to_map(sample.latitude_deg, sample.longitude_deg, mx, my)) return;
  predict(sample.time);
  const double latency = options_.gnss_latency;
  const double sigma = std::max(sample.horizontal_accuracy, 0.1);
  const bool moving = sample.speed > options_.min_course_speed;
  const double course_heading = projection_->heading_from_course(sample.course);
  if (!position_known_) {
    x_[kX] = mx;
    x_[kY] = my;
    p_(kX, kX) = p_(kY, kY) = sigma * sigma;
    position_known_ = true;
    last_fix_ = sample.time;
  }
  if (!heading_known_ && moving) {
    x_[kYaw] = wrap(course_heading);
    p_.row(kYaw).setZero();
    p_.col(kYaw).setZero();
    p_(kYaw, kYaw) = options_.gnss_course_noise * options_.gnss_course_noise;
    heading_known_ = true;
  }
  // Where the motorcycle was `latency` ago, by the present state.
  const double yaw = x_[kYaw], u = x_[kSpeed];
  Eigen::Vector2d y(mx - (x_[kX] - latency * u * std::cos(yaw)),
                    my - (x_[kY] - latency * u * std::sin(yaw)));
  Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
  h(0, kX) = 1.0;
  h(0, kYaw) = latency * u * std::sin(yaw);
  h(0, kSpeed) = -latency * std::cos(yaw);
  h(1, kY) = 1.0;
  h(1, kYaw) = -latency * u * std::cos(yaw);
  h(1, kSpeed) = -latency * std::sin(yaw);
  const Eigen::Matrix2d noise = Eigen::Matrix2d::Identity() * sigma * sigma;
  // A jump (multipath) is refused; fixes refused for long are believed again, the estimate having
  // drifted more than its covariance says.
  const bool reacquire = sample.time - last_fix_ > options_.reacquire_after;
  const double nis = update<2>(y, h, noise, reacquire ? 0.0 : options_.gate);
  if (nis < 0.0) {
    ++statistics_.gnss_rejected;
    return;
  }
  last_fix_ = sample.time;
  double total = nis;
  Eigen::Matrix<double, 1, 1> z, r;
  Eigen::Matrix<double, 1, kStates> row = Eigen::Matrix<double, 1, kStates>::Zero();
  row(0, kSpeed) = 1.0;
  row(0, kAccel) = -latency;
  z << sample.speed - (x_[kSpeed] - latency * x_[kAccel]);
  r << options_.gnss_speed_noise * options_.gnss_speed_noise;
  total += update<1>(z, row, r);
  if (moving) {
    row.setZero();
    row(0, kYaw) = 1.0;
    row(0, kYawRate) = -latency;
    z << wrap(course_heading - (x_[kYaw] - latency * x_[kYawRate]));
    r << options_.gnss_course_noise * options_.gnss_course_noise;
    total += update<1>(z, row, r);
  }
  nis_sum_[2] += total;
  ++nis_count_[2];
}

void Estimator::update_estimate() {
  Estimate& e = estimate_;
  e.time = time_;
  e.x = x_[kX];
  e.y = x_[kY];
  e.yaw = x_[kYaw];
  e.speed = x_[kSpeed];
  e.accel_x = x_[kAccel];
  e.yaw_rate = x_[kYawRate];
  e.yaw_accel = x_[kYawAccel];
  e.roll = x_[kRoll];
  e.roll_rate = x_[kRollRate];
  // The larger axis of the position's error ellipse.
  const double a = p_(kX, kX), b = p_(kY, kY), c = p_(kX, kY);
  e.position_std = std::sqrt(0.5 * (a + b) + std::sqrt(0.25 * (a - b) * (a - b) + c * c));
  e.yaw_std = std::sqrt(p_(kYaw, kYaw));
  e.speed_std = std::sqrt(p_(kSpeed, kSpeed));
  e.roll_std = std::sqrt(p_(kRoll, kRoll));
  if (projection_ != nullptr && position_known_)
    projection_->to_geodetic(e.x, e.y, e.latitude_deg, e.longitude_deg);
  const double outage = position_known_ ? time_ - last_fix_ : 0.0;
  char reason[96];
  e.reason.clear();
  e.degraded = false;
  if (position_known_ && heading_known_) silence_ = 0.0;
  if (!position_known_) {
    e.reason = "no GNSS fix yet";
  } else if (!heading_known_) {
    e.reason = "heading unknown: no GNSS course at speed yet";
  } else if (outage > options_.invalid_after) {
    std::snprintf(reason, sizeof reason, "GNSS outage of %.0f s: position no longer known", outage);
    e.reason = reason;
  } else if (outage > options_.degraded_after) {
    std::snprintf(reason, sizeof reason, "GNSS outage of %.1f s: dead reckoning", outage);
    e.reason = reason;
    e.degraded = true;
  }
  if (silence_ > 0.0) {
    std::snprintf(reason, sizeof reason, "started again after %.1f s without a sensor: ", silence_);
    e.reason.insert(0, reason);
  }
  e.valid = e.reason.empty() || e.degraded;
}

InnovationStatistics Estimator::take_statistics() {
  double* means[3] = {&statistics_.imu, &statistics_.wheels, &statistics_.gnss};
  for (int i = 0; i < 3; ++i) {
    *means[i] = nis_count_[i] > 0 ? nis_sum_[i] / static_cast<double>(nis_count_[i]) : 0.0;
    nis_sum_[i] = 0.0;
    nis_count_[i] = 0;
  }
  return statistics_;
}

}  // namespace aras::fusion
