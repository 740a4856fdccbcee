#include "aras/ridesim/simulation.hpp"

#include <cmath>
#include <sstream>

#include "aras/gateway/signal_codec.hpp"
#include "aras/road/geometry.hpp"
#include "aras/road/road_ahead.hpp"

namespace aras::ridesim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFallenRoll = 1.2;        // past this lean the motorcycle is on the ground [rad]
constexpr double kOffRoad = 6.0;           // this far from the lane centre it has left the road [m]
constexpr double kCollisionRange = 2.0;    // centre to centre [m]
constexpr double kSameLane = 1.5;          // lateral distance within which it is reached [m]
constexpr double kLongestRoute = 20000.0;  // without an end distance [m]
// The HMI_Command counter may advance by this much: one lost frame must not cost the next.
constexpr int kHmiMaxDeltaCounter = 3;

// The rider's regulator is discretised at the period it acts at.
RiderOptions rider_options(RiderOptions rider, const SimulationOptions& options) {
  rider.steering.period = options.rider_period;
  return rider;
}

std::unique_ptr<road::GeoProjection> projection_of(const road::Map& map) {
  try {
    return std::make_unique<road::GeoProjection>(map.header);
  } catch (const road::MapError&) {
    return nullptr;  // no geoReference: the receiver reports no fix
  }
}

road::LanePosition start_of(const road::Map& map, const Scenario& s) {
  const road::Road& road = map.road(s.start_road);
  const int lane = s.start_lane != 0 ? s.start_lane : road::default_lane(road, s.start_s);
  return {&road, lane, s.start_s};
}

std::string at_distance(const std::string& what, double distance) {
  std::ostringstream out;
  out.precision(0);
  out << std::fixed << what << " at " << distance << " m";
  return out.str();
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const gateway::Dbc& dbc,
                       const SimulationOptions& options)
    : scenario_(scenario),
      options_(options),
      dbc_(dbc),
      map_(std::make_unique<road::Map>(road::load_opendrive(scenario.road_file))),
      projection_(projection_of(*map_)),
      route_(std::make_unique<Route>(
          *map_, start_of(*map_, scenario),
          scenario.end.distance > 0.0 ? scenario.end.distance + options.margin : kLongestRoute)),
      plant_(scenario.plant, scenario.friction),
      rider_(rider_options(scenario.rider, options), plant_, *route_),
      sensors_(dbc, scenario.sensors, scenario.faults, projection_.get(), scenario.seed,
               scenario.plant.vehicle.g),
      hmi_checker_(kHmiMaxDeltaCounter),
      rider_every_(
          std::max(1, static_cast<int>(std::lround(options.rider_period / options.plant_step)))) {
  const road::AheadSample start = route_->at(0.0);
  state_ = plant_.upright(start.x, start.y, start.hdg, scenario.start_speed);
  lead_distance_ = scenario.lead.gap;
  lead_speed_ = scenario.lead.speed;
  position_ = route_->project(state_.x[kX], state_.x[kY], state_.x[kYaw]);
  update_truth();
}

void Simulation::advance_to(double until, std::vector<gateway::CanFrame>& frames) {
  if (step_count_ == 0 && summary_.frames == 0) {
    const std::size_t before = frames.size();
    sensors_.emit(truth_, frames);  // the frames due at the start
    summary_.frames += frames.size() - before;
  }
  const std::int64_t last = std::llround(until / options_.plant_step);
  while (!ended() && step_count_ < last) {
    step_plant();
    const std::size_t before = frames.size();
    sensors_.emit(truth_, frames);
    summary_.frames += frames.size() - before;
  }
}

void Simulation::step_plant() {
  const double dt = options_.plant_step;
  const double time = static_cast<double>(step_count_) * dt;
  if (step_count_ % rider_every_ == 0) {
    controls_ =
        rider_.control(time, state_, position_, warning_shown_, rider_every_ * options_.plant_step);
  }
  plant_.step(state_, controls_, dt);
  ++step_count_;
  position_ = route_->project(state_.x[kX], state_.x[kY], state_.x[kYaw]);
  if (scenario_.lead.present) {
    if (time >= scenario_.lead.brake_at)
      lead_speed_ = std::max(scenario_.lead.brake_to, lead_speed_ - scenario_.lead.braking * dt);
    // At the end of the route the lead vehicle waits there (parked beyond the ride).
    lead_distance_ = std::min(lead_distance_ + lead_speed_ * dt, route_->length());
  }
  update_truth();
  check_end();
}

void Simulation::update_truth() {
  const PlantOutputs out = plant_.evaluate(state_, controls_);
  const auto& x = state_.x;
  Truth& t = truth_;
  t.time = static_cast<double>(step_count_) * options_.plant_step;
  t.x = x[kX];
  t.y = x[kY];
  t.yaw = road::wrap_angle(x[kYaw]);
  t.speed = x[kSpeed];
  t.accel_x = out.accel_x;
  t.yaw_rate = x[kYawRate];
  t.yaw_accel = out.yaw_accel;
  t.roll = x[kRoll];
  t.roll_rate = x[kRollRate];
  t.lateral_speed = x[kLateralSpeed];
  t.inertial_accel_x = out.accel_x - x[kLateralSpeed] * x[kYawRate];
  t.com_accel_y = out.com_accel_y;
  t.com_accel_z = out.com_accel_z;
  const road::AheadSample& sample = *position_.sample;
  t.road_id = sample.road != nullptr ? sample.road->id : std::string();
  t.lane = sample.lane;
  t.s = position_.road_s;
  t.n = position_.n;
  t.alpha = position_.alpha;
  t.distance = position_.distance;
  t.curvature = route_->at(position_.distance).kappa;
  t.curve_margin = out.curve_margin;
  t.throttle = controls_.throttle;
  t.front_brake_pressure = x[kFrontPressure];
  t.rear_brake_pressure = x[kRearPressure];
  t.steer = x[kSteer];
  t.front_wheel_speed = out.front_wheel_speed;
  t.rear_wheel_speed = out.rear_wheel_speed;
  t.engine_speed = out.engine_speed;
  t.gear = state_.gear;
  t.abs_active = out.abs_active;
  t.intent = rider_.intent();
  t.hmi_warning = warning_shown_;
  t.lead_present = scenario_.lead.present;
  if (t.lead_present) {
    const road::AheadSample lead = route_->at(lead_distance_);
    t.lead_x = lead.x - scenario_.lead.lane_offset * std::sin(lead.hdg);
    t.lead_y = lead.y + scenario_.lead.lane_offset * std::cos(lead.hdg);
    t.lead_yaw = lead.hdg;
    t.lead_range = lead_distance_ - position_.distance;
    t.lead_speed = lead_speed_;
  }

  summary_.time = t.time;
  summary_.distance = t.distance;
  summary_.max_speed = std::max(summary_.max_speed, t.speed);
  summary_.max_lean = std::max(summary_.max_lean, std::abs(t.roll));
  summary_.min_curve_margin = std::min(summary_.min_curve_margin, t.curve_margin);
  summary_.max_offset = std::max(summary_.max_offset, std::abs(t.n));
}

void Simulation::check_end() {
  const Truth& t = truth_;
  const EndCondition& end = scenario_.end;
  if (std::abs(t.roll) > kFallenRoll) {
    std::ostringstream why;
    why << "the motorcycle fell (roll " << std::lround(std::abs(t.roll) * 180.0 / kPi) << " deg)";
    summary_.ended = at_distance(why.str(), t.distance);
  } else if (std::abs(t.n) > kOffRoad) {
    summary_.ended = at_distance("left the road", t.distance);
  } else if (t.lead_present && t.lead_range < kCollisionRange &&
             std::abs(scenario_.lead.lane_offset - t.n) < kSameLane) {
    std::ostringstream why;
    why << "collided with the lead vehicle at " << std::lround((t.speed - t.lead_speed) * 3.6)
        << " km/h";
    summary_.ended = at_distance(why.str(), t.distance);
  } else if (end.distance > 0.0 && t.distance >= end.distance) {
    summary_.ended = at_distance("distance reached", t.distance);
  } else if (end.time > 0.0 && t.time >= end.time - 0.5 * options_.plant_step) {
    summary_.ended = at_distance("time reached", t.distance);
  } else if (end.end_of_road && t.distance >= route_->length() - 5.0) {
    summary_.ended = at_distance("end of the road", t.distance);
  } else if (t.speed < 0.1 && t.time > 1.0) {
    summary_.ended = at_distance("stopped", t.distance);
  }
}

void Simulation::receive(const gateway::CanFrame& frame) {
  const gateway::DbcMessage* message = dbc_.message("HMI_Command");
  if (message == nullptr || frame.id != message->id || frame.extended != message->extended ||
      frame.length != message->dlc) {
    ++ignored_;
    return;
  }
  if (const auto e2e = gateway::e2e_signals(*message)) {
    if (hmi_checker_.check(*message, *e2e, frame) != gateway::E2eResult::kOk) {
      ++ignored_;
      return;
    }
  }
  std::int64_t icon = 0;
  const gateway::DbcSignal* signal = message->signal("HMI_Icon");
  if (signal == nullptr || !gateway::decode_raw(*signal, frame, icon)) {
    ++ignored_;
    return;
  }
  // Curve ahead, speed limit, frontal collision: a warning. Off or "system unavailable" is not
  // one the rider slows for.
  const bool warning = icon >= 1 && icon <= 3;
  if (warning && !warning_shown_) ++summary_.warnings_seen;
  warning_shown_ = warning;
}

}  // namespace aras::ridesim
