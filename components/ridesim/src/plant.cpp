#include "aras/ridesim/plant.hpp"

#include <algorithm>
#include <cmath>

namespace aras::ridesim {

namespace {

// Below this forward speed the rider has a foot down: the tyres' slip angles (divided by the
// speed) are not meaningful and the rider, not the tyres, holds the motorcycle up [m/s].
constexpr double kFootDownSpeed = 3.0;

double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto upper = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(upper - xs.begin());
  const double t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

}  // namespace

Plant::Plant(const PlantParameters& parameters, double mu) : p_(parameters), mu_(mu) {}

double Plant::full_throttle_torque(double engine_speed) const {
  return interpolate(p_.engine_speeds, p_.engine_torques, engine_speed);
}

PlantOutputs Plant::evaluate(const PlantState& state, const RiderControls& controls) const {
  const auto& x = state.x;
  const auto& v = p_.vehicle;
  PlantOutputs out;
  auto& dx = out.derivative;

  const double u = std::max(x[kSpeed], 0.0);
  const double lateral = x[kLateralSpeed];
  const double r = x[kYawRate];
  const double phi = x[kRoll];
  const double phi_dot = x[kRollRate];
  const double delta = x[kSteer];
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  const double a = p_.wheelbase - p_.rear_to_com;  // centre of mass to the front contact
  const double b = p_.rear_to_com;
  const double arm = v.h - v.r;  // crown-circle centre to the centre of mass (toroidal tyre)
  const double wheel_spin = u / v.R;

  const double ratio =
      state.gear > 0 ? p_.gear_ratios[static_cast<std::size_t>(state.gear - 1)] : 0.0;
  out.engine_speed = engine_speed(state);
  out.engine_force = x[kEngineTorque] * ratio * p_.driveline_efficiency / v.R;
  const double front_brake = p_.front_brake_gain * x[kFrontPressure];
  const double rear_brake = p_.rear_brake_gain * x[kRearPressure];
  out.brake_force = front_brake + rear_brake;
  // A wheel cannot brake a motorcycle that stands still into reverse.
  const double brake_scale = u > 0.05 ? 1.0 : u / 0.05;
  const double front_demand = -front_brake * brake_scale;
  const double rear_demand =
      (out.engine_force - rear_brake) * (u > 0.05 || out.engine_force > 0 ? 1.0 : brake_scale);

  out.drag_force = 0.5 * p_.air_density * p_.drag_area * u * u;
  out.rolling_force = p_.rolling_resistance * v.m * v.g * std::min(1.0, u / 0.5);

  // Longitudinal load transfer from the acceleration the demanded forces would give (one pass:
  // the loads follow the demand, not the saturated forces).
  const double effective_mass = v.m + v.I_W / (v.R * v.R);
  const double accel_estimate =
      (front_demand + rear_demand - out.drag_force - out.rolling_force) / effective_mass;
  const double transfer = v.m * accel_estimate * v.h / p_.wheelbase;
  out.front_load = std::max(0.0, v.m * v.g * b / p_.wheelbase - transfer);
  out.rear_load = std::max(0.0, v.m * v.g * a / p_.wheelbase + transfer);

  const double u_slip = std::max(u, kFootDownSpeed);
  const double front_slip = delta - std::atan((lateral + a * r) / u_slip);
  const double rear_slip = -std::atan((lateral - b * r) / u_slip);
  // Camber = lean to the left = -phi; the front's camber ignores the steering geometry.
  out.front = combined_forces(p_.front_tyre, out.front_load, front_demand, front_slip, -phi, mu_);
  out.rear = combined_forces(p_.rear_tyre, out.rear_load, rear_demand, rear_slip, -phi, mu_);
  // ABS holds a braked wheel past its ellipse near its peak slip, a little below the limit.
  const bool front_abs = front_brake > 0.0 && out.front.utilisation > 1.0;
  const bool rear_abs = rear_brake > 0.0 && out.rear.utilisation > 1.0;
  if (front_abs) out.front.longitudinal *= p_.abs_efficiency;
  if (rear_abs) out.rear.longitudinal *= p_.abs_efficiency;
  out.abs_active = front_abs || rear_abs;
  out.curve_margin =
      1.0 - std::max(std::min(out.front.utilisation, 1.0), std::min(out.rear.utilisation, 1.0));
  out.front_wheel_speed = u * (1.0 + out.front.slip_ratio);
  out.rear_wheel_speed = u * (1.0 + out.rear.slip_ratio);

  const double cos_delta = std::cos(delta), sin_delta = std::sin(delta);
  const double force_x =
      out.rear.longitudinal + out.front.longitudinal * cos_delta - out.front.lateral * sin_delta;
  const double front_lateral = out.front.lateral * cos_delta + out.front.longitudinal * sin_delta;
  const double force_y = out.rear.lateral + front_lateral;

  // Spin angular momentum of the wheels along the leaned axle: yawing it takes a roll moment,
  // rolling it a yaw moment.
  const double spin_momentum = v.I_W * wheel_spin;

  double roll_accel = 0.0, lateral_accel = 0.0, yaw_accel = 0.0;
  if (u >= kFootDownSpeed) {
    // Roll about the centre of mass, with the contact force (F_y, N) acting at the contact point
    // below the crown circle and N = m (g + vertical acceleration of the centre of mass).
    const double inertia = v.m * (v.rho_x * v.rho_x + arm * arm * sin_phi * sin_phi);
    roll_accel =
        (v.m * v.g * arm * sin_phi - v.m * arm * arm * sin_phi * cos_phi * phi_dot * phi_dot +
         (v.r + arm * cos_phi) * force_y + spin_momentum * r * cos_phi) /
        inertia;
    // Lateral: the centre of mass at -arm sin(phi) from the contact line.
    lateral_accel =
        force_y / v.m - u * r + arm * (roll_accel * cos_phi - phi_dot * phi_dot * sin_phi);
    yaw_accel = (a * front_lateral - b * out.rear.lateral - spin_momentum * phi_dot * cos_phi) /
                p_.yaw_inertia;
  } else {
    // Foot down: the rider holds the motorcycle upright and it turns as its wheels point.
    roll_accel = -25.0 * phi - 10.0 * phi_dot;
    lateral_accel = -lateral / 0.1;
    yaw_accel = (u * std::tan(delta) / p_.wheelbase - r) / 0.1;
  }
  double accel_x = (force_x - out.drag_force - out.rolling_force) / effective_mass + lateral * r;
  if (u <= 0.0 && accel_x < 0.0) accel_x = 0.0;

  const double yaw = x[kYaw];
  dx[kX] = u * std::cos(yaw) - lateral * std::sin(yaw);
  dx[kY] = u * std::sin(yaw) + lateral * std::cos(yaw);
  dx[kYaw] = r;
  dx[kSpeed] = accel_x;
  dx[kLateralSpeed] = lateral_accel;
  dx[kYawRate] = yaw_accel;
  dx[kRoll] = phi_dot;
  dx[kRollRate] = roll_accel;
  const double steer_cmd = std::clamp(controls.steer, -p_.max_steer, p_.max_steer);
  dx[kSteer] = (steer_cmd - delta) / p_.steer_lag;
  dx[kFrontPressure] =
      (std::max(controls.front_brake_pressure, 0.0) - x[kFrontPressure]) / p_.brake_lag;
  dx[kRearPressure] =
      (std::max(controls.rear_brake_pressure, 0.0) - x[kRearPressure]) / p_.brake_lag;
  const double throttle = std::clamp(controls.throttle, 0.0, 1.0);
  const double torque_cmd = state.gear > 0 ? throttle * full_throttle_torque(out.engine_speed) -
                                                 (1.0 - throttle) * drag_torque(out.engine_speed)
                                           : 0.0;
  dx[kEngineTorque] = (torque_cmd - x[kEngineTorque]) / p_.engine_lag;

  out.accel_x = accel_x;
  out.roll_accel = roll_accel;
  out.yaw_accel = yaw_accel;
  out.com_accel_y =
      lateral_accel + u * r - arm * (roll_accel * cos_phi - phi_dot * phi_dot * sin_phi);
  out.com_accel_z = -arm * (roll_accel * sin_phi + phi_dot * phi_dot * cos_phi);
  return out;
}

void Plant::step(PlantState& state, const RiderControls& controls, double dt) const {
  PlantState probe = state;
  const auto k1 = evaluate(state, controls).derivative;
  for (int i = 0; i < kPlantStates; ++i) probe.x[i] = state.x[i] + 0.5 * dt * k1[i];
  const auto k2 = evaluate(probe, controls).derivative;
  for (int i = 0; i < kPlantStates; ++i) probe.x[i] = state.x[i] + 0.5 * dt * k2[i];
  const auto k3 = evaluate(probe, controls).derivative;
  for (int i = 0; i < kPlantStates; ++i) probe.x[i] = state.x[i] + dt * k3[i];
  const auto k4 = evaluate(probe, controls).derivative;
  for (int i = 0; i < kPlantStates; ++i)
    state.x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  state.x[kSpeed] = std::max(state.x[kSpeed], 0.0);
  if (state.gear > 0) state.gear = gear_for(state.x[kSpeed], state.gear);
}

int Plant::gear_for(double speed, int current) const {
  const int top = static_cast<int>(p_.gear_ratios.size());
  int gear = std::clamp(current, 1, top);
  const double wheel_spin = speed / p_.vehicle.R;
  while (gear < top &&
         wheel_spin * p_.gear_ratios[static_cast<std::size_t>(gear - 1)] > p_.upshift_speed)
    ++gear;
  while (gear > 1 &&
         wheel_spin * p_.gear_ratios[static_cast<std::size_t>(gear - 1)] < p_.downshift_speed)
    --gear;
  return gear;
}

double Plant::engine_speed(const PlantState& state) const {
  // The engine turns with the rear wheel in gear, at idle below it (the clutch slipping).
  const double ratio =
      state.gear > 0 ? p_.gear_ratios[static_cast<std::size_t>(state.gear - 1)] : 0.0;
  return std::max(p_.idle_speed, std::max(state.x[kSpeed], 0.0) / p_.vehicle.R * ratio);
}

double Plant::drag_torque(double engine_speed) const {
  return p_.engine_drag * engine_speed / p_.engine_speeds.back();
}

double Plant::steady_lean(double speed, double curvature) const {
  const auto& v = p_.vehicle;
  const double arm = v.h - v.r;
  const double lateral = speed * speed * curvature;
  // arm g sin(l) = lateral (r + arm cos(l)) + (I_W / m)(u / R) u kappa cos(l), l the lean into
  // the turn: A sin(l) - B cos(l) = D.
  const double a = arm * v.g;
  const double b = lateral * arm + v.I_W / v.m * speed / v.R * speed * curvature;
  const double d = lateral * v.r;
  const double lean_in = std::atan2(b, a) + std::asin(std::clamp(d / std::hypot(a, b), -1.0, 1.0));
  return -lean_in;  // a left turn leans left: negative roll
}

double Plant::engine_braking(const PlantState& state) const {
  if (state.gear <= 0) return 0.0;
  const double ratio = p_.gear_ratios[static_cast<std::size_t>(state.gear - 1)];
  return -drag_torque(engine_speed(state)) * ratio * p_.driveline_efficiency / p_.vehicle.R;
}

double Plant::throttle_for(const PlantState& state, double force) const {
  if (state.gear <= 0) return 0.0;
  const double ratio = p_.gear_ratios[static_cast<std::size_t>(state.gear - 1)];
  const double torque = force * p_.vehicle.R / (ratio * p_.driveline_efficiency);
  const double speed = engine_speed(state);
  const double drag = drag_torque(speed);
  // torque = throttle * full - (1 - throttle) * drag
  return std::clamp((torque + drag) / (full_throttle_torque(speed) + drag), 0.0, 1.0);
}

PlantState Plant::upright(double x, double y, double yaw, double speed) const {
  PlantState state;
  state.x[kX] = x;
  state.x[kY] = y;
  state.x[kYaw] = yaw;
  state.x[kSpeed] = speed;
  // The highest gear that keeps the engine above its change-down speed with some margin, as a
  // rider cruising would choose.
  state.gear = 1;
  for (std::size_t g = p_.gear_ratios.size(); g >= 1; --g) {
    if (speed / p_.vehicle.R * p_.gear_ratios[g - 1] >= 1.2 * p_.downshift_speed) {
      state.gear = static_cast<int>(g);
      break;
    }
  }
  // The engine holds the speed against drag and rolling resistance.
  const double resistance =
      0.5 * p_.air_density * p_.drag_area * speed * speed +
      p_.rolling_resistance * p_.vehicle.m * p_.vehicle.g * std::min(1.0, speed / 0.5);
  const double ratio = p_.gear_ratios[static_cast<std::size_t>(state.gear - 1)];
  state.x[kEngineTorque] = resistance * p_.vehicle.R / (ratio * p_.driveline_efficiency);
  return state;
}

double Plant::kinetic_energy(const PlantState& state) const {
  const auto& v = p_.vehicle;
  const double u = state.x[kSpeed];
  const double lateral = state.x[kLateralSpeed];
  return 0.5 * (v.m + v.I_W / (v.R * v.R)) * u * u + 0.5 * v.m * lateral * lateral +
         0.5 * p_.yaw_inertia * state.x[kYawRate] * state.x[kYawRate];
}

PlantParameters load_plant(const runtime::ConfigNode& plant,
                           const vehicle::VehicleParameters& vehicle) {
  PlantParameters p;
  p.vehicle = vehicle;
  p.wheelbase = plant.number_or("wheelbase", p.wheelbase, 0.8, 2.5);
  p.rear_to_com = plant.number_or("rear_to_com", p.rear_to_com, 0.05, p.wheelbase - 0.05);
  p.yaw_inertia = plant.number_or("yaw_inertia", p.yaw_inertia, 1.0, 500.0);
  const auto tyre = [&](const char* key, TyreParameters& t) {
    if (!plant.has(key)) return;
    const runtime::ConfigNode node = plant.child(key);
    t.cornering_stiffness = node.number_or("cornering_stiffness", t.cornering_stiffness, 1.0, 50.0);
    t.camber_stiffness = node.number_or("camber_stiffness", t.camber_stiffness, 0.0, 3.0);
    t.lateral_shape = node.number_or("lateral_shape", t.lateral_shape, 1.0, 1.6);
    t.lateral_curvature = node.number_or("lateral_curvature", t.lateral_curvature, -1.0, 0.9);
    t.slip_stiffness = node.number_or("slip_stiffness", t.slip_stiffness, 1.0, 60.0);
    // Above 1: at C = 1 the formula's peak lies at infinite slip.
    t.longitudinal_shape = node.number_or("longitudinal_shape", t.longitudinal_shape, 1.05, 1.8);
  };
  tyre("front_tyre", p.front_tyre);
  tyre("rear_tyre", p.rear_tyre);
  p.drag_area = plant.number_or("drag_area", p.drag_area, 0.0, 3.0);
  p.air_density = plant.number_or("air_density", p.air_density, 0.5, 1.5);
  p.rolling_resistance = plant.number_or("rolling_resistance", p.rolling_resistance, 0.0, 0.1);
  p.engine_drag = plant.number_or("engine_drag", p.engine_drag, 0.0, 200.0);
  p.idle_speed = plant.number_or("idle_speed", p.idle_speed, 50.0, 300.0);
  p.engine_lag = plant.number_or("engine_lag", p.engine_lag, 0.005, 1.0);
  p.driveline_efficiency =
      plant.number_or("driveline_efficiency", p.driveline_efficiency, 0.5, 1.0);
  p.upshift_speed = plant.number_or("upshift_speed", p.upshift_speed, 200.0, 2000.0);
  p.downshift_speed =
      plant.number_or("downshift_speed", p.downshift_speed, 100.0, p.upshift_speed * 0.9);
  p.front_brake_gain = plant.number_or("front_brake_gain", p.front_brake_gain, 1e-6, 1e-2);
  p.rear_brake_gain = plant.number_or("rear_brake_gain", p.rear_brake_gain, 1e-6, 1e-2);
  p.brake_lag = plant.number_or("brake_lag", p.brake_lag, 0.005, 1.0);
  p.abs_efficiency = plant.number_or("abs_efficiency", p.abs_efficiency, 0.5, 1.0);
  p.steer_lag = plant.number_or("steer_lag", p.steer_lag, 0.005, 0.5);
  p.max_steer = plant.number_or("max_steer", p.max_steer, 0.05, 1.0);
  return p;
}

}  // namespace aras::ridesim
