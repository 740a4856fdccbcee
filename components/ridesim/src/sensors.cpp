#include "aras/ridesim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "aras/gateway/e2e.hpp"
#include "aras/gateway/signal_codec.hpp"

namespace aras::ridesim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBar = 1e5;                  // [Pa]
constexpr double kRpm = 2.0 * kPi / 60.0;     // [rad/s]
constexpr double kBrakeSwitchPressure = 2e5;  // the brake light switch closes above [Pa]
// The GNSS latency history: enough plant steps for the longest latency allowed (1 s at 2 ms).
constexpr std::size_t kHistory = 600;

// The vehicle's sensor messages in the order they go out at one instant: of each pair the one
// the gateway publishes its topic on goes last, so that the sample holds values of one instant.
const char* const kMessages[] = {"IMU_Accel",     "IMU_Rates",      "GNSS_Position",
                                 "GNSS_Velocity", "VIF_RiderInput", "VIF_WheelSpeed",
                                 "RADAR_Target"};

// The messages' <Name>Status signals carry the sensor's fault bit (bit 0).
bool is_status_signal(const std::string& name) {
  return name.size() > 6 && name.compare(name.size() - 6, 6, "Status") == 0;
}

std::int64_t to_ns(double seconds) { return std::llround(seconds * 1e9); }

// Sets (or adds) `signal`'s value.
void set(gateway::MessageEncoder::Values& values, const gateway::DbcSignal* signal, double value) {
  for (auto& [s, v] : values) {
    if (s == signal) {
      v = value;
      return;
    }
  }
  values.emplace_back(signal, value);
}

}  // namespace

SensorOptions load_sensor_options(const runtime::ConfigNode* section) {
  SensorOptions o;
  if (section == nullptr) return o;
  const runtime::ConfigNode& s = *section;
  o.gyro_noise = s.number_or("gyro_noise", o.gyro_noise, 0.0, 1.0);
  o.accel_noise = s.number_or("accel_noise", o.accel_noise, 0.0, 10.0);
  const auto axes = [&](const char* key, double* bias, double limit) {
    if (!s.has(key)) return;
    const runtime::ConfigNode b = s.child(key);
    bias[0] = b.number_or("x", 0.0, -limit, limit);
    bias[1] = b.number_or("y", 0.0, -limit, limit);
    bias[2] = b.number_or("z", 0.0, -limit, limit);
  };
  axes("gyro_bias", o.gyro_bias, 0.5);
  axes("accel_bias", o.accel_bias, 5.0);
  o.gnss_position_noise = s.number_or("gnss_position_noise", o.gnss_position_noise, 0.0, 25.0);
  o.gnss_velocity_noise = s.number_or("gnss_velocity_noise", o.gnss_velocity_noise, 0.0, 5.0);
  o.gnss_course_noise = s.number_or("gnss_course_noise", o.gnss_course_noise, 0.0, 1.0);
  o.gnss_altitude_noise = s.number_or("gnss_altitude_noise", o.gnss_altitude_noise, 0.0, 50.0);
  o.gnss_latency = s.number_or("gnss_latency", o.gnss_latency, 0.0, 1.0);
  if (s.has("gnss_outages")) {
    const runtime::ConfigNode outages = s.child("gnss_outages");
    for (const std::string& name : outages.keys()) {
      const runtime::ConfigNode outage = outages.child(name);
      Interval interval;
      interval.from = outage.number("from", 0.0, 1e6);
      interval.to = outage.number("to", interval.from, 1e6);
      o.gnss_outages.push_back(interval);
    }
  }
  o.wheel_speed_noise = s.number_or("wheel_speed_noise", o.wheel_speed_noise, 0.0, 5.0);
  o.radar_range_noise = s.number_or("radar_range_noise", o.radar_range_noise, 0.0, 10.0);
  o.radar_range_rate_noise =
      s.number_or("radar_range_rate_noise", o.radar_range_rate_noise, 0.0, 5.0);
  o.radar_azimuth_noise = s.number_or("radar_azimuth_noise", o.radar_azimuth_noise, 0.0, 0.5);
  o.radar_max_range = s.number_or("radar_max_range", o.radar_max_range, 1.0, 650.0);
  o.radar_field_of_view = s.number_or("radar_field_of_view", o.radar_field_of_view, 0.01, 2.0);
  o.dropout = s.number_or("dropout", o.dropout, 0.0, 1.0);
  return o;
}

std::vector<Fault> load_faults(const runtime::ConfigNode& section, const gateway::Dbc& dbc) {
  std::vector<Fault> faults;
  for (const std::string& name : section.keys()) {
    const runtime::ConfigNode f = section.child(name);
    Fault fault;
    const std::string kind =
        f.choice("kind", {"bad_crc", "counter_jump", "stale", "out_of_range", "fault_bit"});
    fault.kind = kind == "bad_crc"        ? Fault::Kind::kBadCrc
                 : kind == "counter_jump" ? Fault::Kind::kCounterJump
                 : kind == "stale"        ? Fault::Kind::kStale
                 : kind == "out_of_range" ? Fault::Kind::kOutOfRange
                                          : Fault::Kind::kFaultBit;
    fault.message = f.text("message");
    const gateway::DbcMessage* message = dbc.message(fault.message);
    if (message == nullptr || std::find(std::begin(kMessages), std::end(kMessages),
                                        fault.message) == std::end(kMessages)) {
      throw runtime::ConfigError(f.where("message") + ": " + fault.message +
                                 " is not a sensor message the simulator sends");
    }
    if ((fault.kind == Fault::Kind::kBadCrc || fault.kind == Fault::Kind::kCounterJump) &&
        !gateway::e2e_signals(*message)) {
      throw runtime::ConfigError(f.where("kind") + ": " + fault.message +
                                 " has no E2E counter and CRC to corrupt");
    }
    fault.at = f.number("at", 0.0, 1e6);
    fault.duration = f.number_or("duration", 1.0, 0.0, 1e6);
    if (fault.kind == Fault::Kind::kOutOfRange) {
      fault.signal = f.text("signal");
      const gateway::DbcSignal* signal = message->signal(fault.signal);
      if (signal == nullptr)
        throw runtime::ConfigError(f.where("signal") + ": " + fault.message + " has no signal " +
                                   fault.signal);
      fault.value = f.number("value", -1e9, 1e9);
      std::int64_t raw = 0;
      if (!gateway::to_raw(*signal, fault.value, raw))
        throw runtime::ConfigError(f.where("value") + ": does not fit " + fault.signal +
                                   "'s bits; an out-of-range value must still be encodable");
    }
    if (fault.kind == Fault::Kind::kCounterJump)
      fault.jump = static_cast<int>(f.integer_or("jump", fault.jump, 1, 14));
    if (fault.kind == Fault::Kind::kFaultBit) {
      const bool has_status = std::any_of(
          message->signals.begin(), message->signals.end(),
          [](const gateway::DbcSignal& signal) { return is_status_signal(signal.name); });
      if (!has_status)
        throw runtime::ConfigError(f.where("kind") + ": " + fault.message +
                                   " has no status signal to set a fault bit in");
    }
    faults.push_back(fault);
  }
  return faults;
}

Sensors::Sensors(const gateway::Dbc& dbc, const SensorOptions& options, std::vector<Fault> faults,
                 const road::GeoProjection* projection, std::uint64_t seed, double gravity)
    : dbc_(dbc),
      options_(options),
      gravity_(gravity),
      faults_(std::move(faults)),
      fault_started_(faults_.size(), false),
      projection_(projection),
      encoder_(dbc),
      random_(seed),
      history_(kHistory) {
  values_.reserve(16);
  for (const Fault& fault : faults_) {
    const gateway::DbcMessage* message = dbc.message(fault.message);
    fault_signals_.push_back(
        message != nullptr && !fault.signal.empty() ? message->signal(fault.signal) : nullptr);
  }
  for (const char* name : kMessages) {
    const gateway::DbcMessage* message = dbc.message(name);
    if (message == nullptr || !message->cycle_time_ms)
      throw gateway::DbcError(std::string("the DBC has no cyclic message ") + name +
                              ", which the simulated sensors send");
    const std::int64_t period = static_cast<std::int64_t>(*message->cycle_time_ms) * 1000000;
    schedule_.push_back({message, period, 0});
  }
}

double Sensors::noise(double sigma) { return sigma > 0.0 ? sigma * normal_(random_) : 0.0; }

void Sensors::emit(const Truth& truth, std::vector<gateway::CanFrame>& frames) {
  head_ = (head_ + 1) % history_.size();
  history_[head_] = {truth.time, truth.x, truth.y, truth.yaw, truth.speed, truth.lateral_speed};
  stored_ = std::min(stored_ + 1, history_.size());
  const std::int64_t now = to_ns(truth.time);
  for (Scheduled& entry : schedule_) {
    // Every instant due, should the caller step more coarsely than a message's cycle.
    while (entry.next_ns <= now) {
      const double time = static_cast<double>(entry.next_ns) * 1e-9;
      entry.next_ns += entry.period_ns;
      values_.clear();
      measure(*entry.message, truth, values_);
      send(*entry.message, time, values_, frames);
    }
  }
}

const Sensors::Kinematics& Sensors::delayed(double time) const {
  // The newest sample at or before `time`, else the oldest kept.
  std::size_t index = head_;
  for (std::size_t n = 0; n + 1 < stored_; ++n) {
    if (history_[index].time <= time + 1e-9) break;
    index = (index + history_.size() - 1) % history_.size();
  }
  return history_[index];
}

void Sensors::measure(const gateway::DbcMessage& message, const Truth& t, Values& v) {
  const std::string& name = message.name;
  // By name without building a std::string: the loop allocates nothing.
  const auto put = [&](const char* signal_name, double value) {
    for (const gateway::DbcSignal& signal : message.signals) {
      if (std::strcmp(signal.name.c_str(), signal_name) == 0) {
        set(v, &signal, value);
        return;
      }
    }
    throw gateway::DbcError(message.name + " has no signal " + signal_name +
                            ", which the simulated sensor sends");
  };
  const double sin_phi = std::sin(t.roll), cos_phi = std::cos(t.roll);
  if (name == "IMU_Rates") {
    // The body frame is rolled by phi about x: the yaw rate splits into the body's y and z.
    put("IMU_RollRate", t.roll_rate + options_.gyro_bias[0] + noise(options_.gyro_noise));
    put("IMU_PitchRate", t.yaw_rate * sin_phi + options_.gyro_bias[1] + noise(options_.gyro_noise));
    put("IMU_YawRate", t.yaw_rate * cos_phi + options_.gyro_bias[2] + noise(options_.gyro_noise));
    put("IMU_RatesStatus", 0);
  } else if (name == "IMU_Accel") {
    // Specific force = acceleration - gravity, rotated into the rolled body frame.
    const double up = t.com_accel_z + gravity_;
    put("IMU_AccelX", t.inertial_accel_x + options_.accel_bias[0] + noise(options_.accel_noise));
    put("IMU_AccelY", cos_phi * t.com_accel_y + sin_phi * up + options_.accel_bias[1] +
                          noise(options_.accel_noise));
    put("IMU_AccelZ", -sin_phi * t.com_accel_y + cos_phi * up + options_.accel_bias[2] +
                          noise(options_.accel_noise));
    put("IMU_AccelStatus", 0);
  } else if (name == "GNSS_Position" || name == "GNSS_Velocity") {
    const Kinematics& then = delayed(t.time - options_.gnss_latency);
    const bool outage =
        std::any_of(options_.gnss_outages.begin(), options_.gnss_outages.end(),
                    [&](const Interval& i) { return t.time >= i.from && t.time < i.to; });
    const bool fix = !outage && projection_ != nullptr;
    if (name == "GNSS_Position") {
      double latitude = 0.0, longitude = 0.0;
      const bool placed =
          fix && projection_->to_geodetic(then.x + noise(options_.gnss_position_noise),
                                          then.y + noise(options_.gnss_position_noise), latitude,
                                          longitude);
      put("GNSS_Latitude", placed ? latitude : 0.0);
      put("GNSS_Longitude", placed ? longitude : 0.0);
    } else {
      const double ground_speed = std::hypot(then.speed, then.lateral_speed);
      const double heading = then.yaw + std::atan2(then.lateral_speed, then.speed);
      double course = projection_ != nullptr ? projection_->course_from_heading(heading) : 0.0;
      if (ground_speed > 2.0) course += noise(options_.gnss_course_noise);
      course = std::fmod(std::fmod(course, 2.0 * kPi) + 2.0 * kPi, 2.0 * kPi);
      put("GNSS_Speed",
          fix ? std::max(0.0, ground_speed + noise(options_.gnss_velocity_noise)) : 0.0);
      put("GNSS_Course", fix ? std::min(course * 180.0 / kPi, 359.99) : 0.0);
      put("GNSS_Altitude", fix ? noise(options_.gnss_altitude_noise) : 0.0);
      put("GNSS_FixType", fix ? 3 : 0);  // Fix3D, NoFix
      put("GNSS_NumSats", fix ? 12 : 0);
      put("GNSS_HorizontalAccuracy", fix ? std::max(options_.gnss_position_noise, 0.1) : 25.5);
    }
  } else if (name == "VIF_WheelSpeed") {
    put("VIF_FrontWheelSpeed", t.front_wheel_speed + noise(options_.wheel_speed_noise));
    put("VIF_RearWheelSpeed", t.rear_wheel_speed + noise(options_.wheel_speed_noise));
    put("VIF_VehicleSpeed", t.rear_wheel_speed);
    put("VIF_WheelStatus", t.abs_active ? 4 : 0);
  } else if (name == "VIF_RiderInput") {
    put("VIF_Throttle", 100.0 * t.throttle);
    put("VIF_FrontBrakePressure", t.front_brake_pressure / kBar);
    put("VIF_RearBrakePressure", t.rear_brake_pressure / kBar);
    put("VIF_BrakeSwitch",
        std::max(t.front_brake_pressure, t.rear_brake_pressure) > kBrakeSwitchPressure ? 1 : 0);
    put("VIF_Gear", t.gear);
    put("VIF_EngineSpeed", t.engine_speed / kRpm);
    put("VIF_RiderStatus", 0);
  } else if (name == "RADAR_Target") {
    double range = 0.0, rate = 0.0, azimuth = 0.0;
    bool valid = false;
    if (t.lead_present) {
      const double dx = t.lead_x - t.x, dy = t.lead_y - t.y;
      range = std::hypot(dx, dy);
      azimuth = std::remainder(std::atan2(dy, dx) - t.yaw, 2.0 * kPi);
      // Both velocities along the line of sight (map-frame bearing): the range's rate.
      const double bearing = std::atan2(dy, dx);
      rate = t.lead_speed * std::cos(t.lead_yaw - bearing) -
             (t.speed * std::cos(t.yaw - bearing) - t.lateral_speed * std::sin(t.yaw - bearing));
      valid =
          range <= options_.radar_max_range && std::abs(azimuth) <= options_.radar_field_of_view;
    }
    put("RADAR_Range", valid ? range + noise(options_.radar_range_noise) : 0.0);
    put("RADAR_RangeRate", valid ? rate + noise(options_.radar_range_rate_noise) : 0.0);
    put("RADAR_Azimuth", valid ? azimuth + noise(options_.radar_azimuth_noise) : 0.0);
    put("RADAR_TargetValid", valid ? 1 : 0);
    put("RADAR_Status", 0);
  }
  // A sensor saturates at what its signal carries; the IMU says so in its status.
  bool saturated = false;
  for (auto& [signal, value] : v) {
    if (signal->minimum == 0.0 && signal->maximum == 0.0) continue;
    const double clamped = std::clamp(value, signal->minimum, signal->maximum);
    saturated = saturated || clamped != value;
    value = clamped;
  }
  if (saturated && name == "IMU_Rates") put("IMU_RatesStatus", 2);
  if (saturated && name == "IMU_Accel") put("IMU_AccelStatus", 2);
}

void Sensors::send(const gateway::DbcMessage& message, double time, Values& values,
                   std::vector<gateway::CanFrame>& frames) {
  bool bad_crc = false;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& fault = faults_[i];
    if (fault.message != message.name || time < fault.at) continue;
    if (fault.kind == Fault::Kind::kCounterJump) {
      if (!fault_started_[i]) encoder_.skip_counter(message, fault.jump);
      fault_started_[i] = true;
      continue;
    }
    if (time >= fault.at + fault.duration) continue;
    switch (fault.kind) {
      case Fault::Kind::kStale:
        return;
      case Fault::Kind::kBadCrc:
        bad_crc = true;
        break;
      case Fault::Kind::kOutOfRange:
        set(values, fault_signals_[i], fault.value);
        break;
      case Fault::Kind::kFaultBit:
        for (auto& [signal, value] : values) {
          if (is_status_signal(signal->name))
            value = static_cast<double>(static_cast<int>(value) | 1);
        }
        break;
      case Fault::Kind::kCounterJump:
        break;
    }
  }
  gateway::CanFrame frame;
  std::string error;
  if (!encoder_.encode(message, values, frame, error)) {
    // Every value was clamped into its signal or checked at load: a failure is a bug here.
    throw std::logic_error("ridesim: " + error);
  }
  if (bad_crc) {
    if (const auto e2e = gateway::e2e_signals(message)) {
      std::int64_t crc = 0;
      gateway::decode_raw(*e2e->crc, frame, crc);
      gateway::encode_raw(*e2e->crc, crc ^ 0xFF, frame);
    }
  }
  // Lost after its counter advanced, as on the wire: the receiver counts it as lost.
  if (options_.dropout > 0.0 && uniform_(random_) < options_.dropout) {
    ++dropped_;
    return;
  }
  frame.timestamp = time;
  frame.channel = "can0";
  frames.push_back(frame);
}

}  // namespace aras::ridesim
