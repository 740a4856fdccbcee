// The simulated riders: one controller with the hands and wrist of a rider (a lean controller that
// steers to the lean it wants, a speed controller on throttle and brakes) and four ways of
// choosing speed and lean, the scenario's rider models.
//   constant speed  holds its set speed and follows the lane centre by preview,
//                   never slowing for curves: the paper's Fig. 7 rider;
//   comfortable     slows early for curves and limits, inside a g-g envelope of its own: a speed
//                   profile over the road ahead with lateral, braking and driving limits;
//   late braker     the same profile with hard limits: brakes late and hard;
//   reactive        the constant-speed rider who, `reaction_time` after the HMI shows a warning
//                   (HMI_Command on CAN), closes the throttle and brakes at `reaction_braking`
//                   until the warning clears, then holds the speed it has.
#pragma once

#include <string>
#include <vector>

#include "aras/ridesim/plant.hpp"
#include "aras/ridesim/route.hpp"
#include "aras/ridesim/steering.hpp"
#include "aras/runtime/config.hpp"

namespace aras::ridesim {

enum class RiderModel { kConstantSpeed, kComfortable, kLateBraker, kReactive };
const char* to_string(RiderModel model);

enum class RiderIntent { kCruising, kBrakingForCurve, kReactingToHmi };
const char* to_string(RiderIntent intent);

struct RiderOptions {
  RiderModel model = RiderModel::kConstantSpeed;
  double set_speed = 25.0;  // speed held on the straight [m/s] > 0
  // Path following.
  double preview_time = 0.35;  // the lane's curvature is read this far ahead in time [s]
  SteeringOptions steering;    // the hands' regulator (offset_tolerance, heading_tolerance)
  double max_lean = 0.9;       // the rider never asks for more lean [rad] > 0
  // Speed control.
  double speed_gain = 1.0;         // commanded acceleration per speed error [1/s] > 0
  double max_braking = 8.0;        // the hardest deceleration the rider ever commands [m/s^2]
  double front_brake_share = 0.7;  // of the brake force on the front wheel [-], 0..1
  // The speed profile of the comfortable and late-braking riders (their g-g envelope).
  double lateral_accel = 4.0;       // curve speeds: sqrt(lateral_accel / |kappa|) [m/s^2] > 0
  double braking = 2.5;             // deceleration before curves and limits [m/s^2] > 0
  double accel = 1.5;               // acceleration out of them [m/s^2] > 0
  double profile_length = 300.0;    // road ahead the profile covers [m] > 0
  double speed_limit_factor = 0.0;  // ride at this times the legal limit; 0 ignores limits [-]
  // The reactive rider.
  double reaction_time = 1.0;     // from the warning shown to the hands acting [s] >= 0
  double reaction_braking = 3.0;  // deceleration of the reaction [m/s^2] > 0
  bool hmi = true;                // false: the rider ignores the HMI (the baseline rides) [-]
};

// The `rider:` file (its `model:` and parameters), each key overridden by `overrides` where it
// has one (the scenario's `rider:` map). `set_speed` defaults to `start_speed`.
RiderOptions load_rider(const runtime::ConfigNode& file, const runtime::ConfigNode* overrides,
                        double start_speed);

class Rider {
 public:
  // `plant` and `route` outlive the rider.
  Rider(const RiderOptions& options, const Plant& plant, const Route& route);

  // The controls for the next rider period, from the motorcycle's state and where it is, and
  // whether the HMI shows a warning now.
  RiderControls control(double time, const PlantState& state, const RoutePosition& position,
                        bool warning_shown, double dt);

  RiderIntent intent() const { return intent_; }
  const RiderOptions& options() const { return options_; }
  // The lean of the turn the rider rode for last [rad].
  double lean_command() const { return lean_command_; }

 private:
  // The comfortable and late-braking riders' speed profile over the road ahead of `from` [m],
  // riding at `speed` [m/s] now, and its speed `ahead` metres on [m/s].
  void update_profile(double from, double speed);
  double profile_at(double ahead) const;
  void speed_to_controls(const PlantState& state, double accel, RiderControls& controls) const;

  RiderOptions options_;
  const Plant& plant_;
  const Route& route_;
  RiderIntent intent_ = RiderIntent::kCruising;
  double lean_command_ = 0.0;
  Steering steering_;
  double speed_integral_ = 0.0;  // [m/s]
  double warning_since_ = -1.0;  // [s], < 0: no warning shown
  bool reacted_ = false;
  std::vector<double> profile_;    // workspace of update_profile: speeds [m/s]
  std::vector<double> curvature_;  // and |kappa| of its points [1/m]
};

}  // namespace aras::ridesim
