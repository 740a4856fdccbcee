// What the rider finds comfortable (the rider capability envelope, paper Fig. 4) and what the
// tyres can give (the friction ellipse, Eq. 9). Comfortable accelerations are fractions of the
// adherence limits, so a plan inside the envelope is always inside the friction ellipse too.
#pragma once

#include <string>

namespace aras::cw {

// One rider class (config/cw/profiles/*.yaml). The envelope is a diamond in (a_x, a_y):
// |a_y| / ay_max + a_x / ax_accel_max <= 1 when accelerating, -a_x / ax_brake_max when braking.
struct RiderProfile {
  std::string name = "normal";  // [-]
  double ax_brake_max = 4.0;    // comfortable braking deceleration, > 0 [m/s^2]
  double ax_accel_max = 2.5;    // comfortable acceleration, > 0 [m/s^2]
  double ay_max = 4.0;          // comfortable lateral acceleration, > 0 [m/s^2]
  double jx_comfort = 4.0;      // comfortable longitudinal jerk magnitude, > 0 [m/s^3]
  double jpsi_comfort = 0.6;    // comfortable yaw jerk magnitude, > 0 [rad/s^3]
};

// Tyre adherence: the ellipse a_x^2/ax_max^2 + a_y^2/ay_max^2 <= 1 (Eq. 9).
struct FrictionLimits {
  double ax_max = 8.0;  // longitudinal adherence limit [m/s^2] > 0
  double ay_max = 8.0;  // lateral adherence limit [m/s^2] > 0
};

// The four sides of the diamond, each <= 1 inside the envelope; the largest is the envelope use.
template <class T>
void envelope_sides(const RiderProfile& rider, const T& a_x, const T& a_y, T* sides) {
  sides[0] = a_x / rider.ax_accel_max + a_y / rider.ay_max;
  sides[1] = a_x / rider.ax_accel_max - a_y / rider.ay_max;
  sides[2] = -a_x / rider.ax_brake_max + a_y / rider.ay_max;
  sides[3] = -a_x / rider.ax_brake_max - a_y / rider.ay_max;
}
inline constexpr int kEnvelopeSides = 4;

// Envelope use in [0, inf): 1 on the envelope's border.
double envelope_use(const RiderProfile& rider, double a_x, double a_y);

}  // namespace aras::cw
