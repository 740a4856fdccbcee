// The motorcycle's sensors as the vehicle's ECUs would put them on CAN: IMU, GNSS receiver,
// vehicle interface (wheel speeds, rider inputs, gear, engine) and the forward radar, each message
// at its DBC GenMsgCycleTime, encoded and E2E-protected through the gateway core's
// MessageEncoder (the same code the gateway transmits with), with the scenario's white noise,
// biases, dropouts, GNSS latency and outages, and injected faults.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "aras/gateway/can_frame.hpp"
#include "aras/gateway/message_encoder.hpp"
#include "aras/ridesim/truth.hpp"
#include "aras/road/geo_projection.hpp"
#include "aras/runtime/config.hpp"

namespace aras::ridesim {

struct Interval {
  double from = 0.0, to = 0.0;  // [s], from <= t < to
};

// The `sensors:` section of a scenario. Noise is one standard deviation per sample.
struct SensorOptions {
  double gyro_noise = 0.003;             // [rad/s]
  double gyro_bias[3] = {0, 0, 0};       // x, y, z [rad/s]
  double accel_noise = 0.05;             // [m/s^2]
  double accel_bias[3] = {0, 0, 0};      // x, y, z [m/s^2]
  double gnss_position_noise = 0.4;      // per horizontal axis [m]
  double gnss_velocity_noise = 0.05;     // speed over ground [m/s]
  double gnss_course_noise = 0.005;      // course over ground, above 2 m/s [rad]
  double gnss_altitude_noise = 0.8;      // [m]
  double gnss_latency = 0.05;            // the fix describes the motorcycle this long ago [s]
  std::vector<Interval> gnss_outages;    // no fix (FixType NoFix, 0 satellites)
  double wheel_speed_noise = 0.02;       // [m/s]
  double radar_range_noise = 0.1;        // [m]
  double radar_range_rate_noise = 0.05;  // [m/s]
  double radar_azimuth_noise = 0.002;    // [rad]
  double radar_max_range = 150.0;        // targets farther are not reported [m]
  double radar_field_of_view = 0.35;     // half angle [rad]
  double dropout = 0.0;                  // probability that a frame is not sent [-], 0..1
};

// An injected fault: from `at` for `duration` seconds, every frame of `message` is affected.
struct Fault {
  enum class Kind { kBadCrc, kCounterJump, kStale, kOutOfRange, kFaultBit } kind;
  std::string message;
  double at = 0.0;        // [s]
  double duration = 0.0;  // [s] (a counter jump happens once, at `at`)
  std::string signal;     // kOutOfRange: the signal set to `value`
  double value = 0.0;     // its physical value
  // kCounterJump: counter values skipped [-], 1..14. A receiver allowing a counter to advance by
  // up to D (the gateway's max_delta_counter, 3) counts a jump below D as lost frames and refuses
  // a larger one as a skipped counter.
  int jump = 5;
};

// `section` may be null (all defaults). Faults are read by load_faults against the DBC: a CRC or
// counter fault on a message without E2E protection, a signal the message does not have, or an
// out-of-range value that does not fit its signal's bits is a ConfigError naming the key.
SensorOptions load_sensor_options(const runtime::ConfigNode* section);
std::vector<Fault> load_faults(const runtime::ConfigNode& section, const gateway::Dbc& dbc);

class Sensors {
 public:
  // `dbc` and `projection` (null: no GNSS fix can be computed, the receiver reports NoFix)
  // outlive the sensors; `gravity` is the plant's [m/s^2], which the accelerometer senses.
  Sensors(const gateway::Dbc& dbc, const SensorOptions& options, std::vector<Fault> faults,
          const road::GeoProjection* projection, std::uint64_t seed, double gravity);

  // Frames due in (previous time, truth.time], each stamped with its own time, in the order the
  // gateway assembles them (the message a topic publishes on last).
  void emit(const Truth& truth, std::vector<gateway::CanFrame>& frames);

  // Frames not sent because of a dropout, since the start [-]. A dropped frame still advances
  // its E2E counter, as a frame lost on the wire does.
  std::uint64_t dropped() const { return dropped_; }

 private:
  struct Scheduled {
    const gateway::DbcMessage* message;
    std::int64_t period_ns;
    std::int64_t next_ns;
  };
  // What the GNSS receiver's latency needs of an earlier truth.
  struct Kinematics {
    double time, x, y, yaw, speed, lateral_speed;
  };
  using Values = gateway::MessageEncoder::Values;
  void measure(const gateway::DbcMessage& message, const Truth& truth, Values& values);
  void send(const gateway::DbcMessage& message, double time, Values& values,
            std::vector<gateway::CanFrame>& frames);
  double noise(double sigma);
  const Kinematics& delayed(double time) const;

  const gateway::Dbc& dbc_;
  SensorOptions options_;
  double gravity_;
  std::vector<Fault> faults_;
  std::vector<const gateway::DbcSignal*> fault_signals_;  // per fault: its out-of-range signal
  std::vector<bool> fault_started_;
  const road::GeoProjection* projection_;
  gateway::MessageEncoder encoder_;
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<Scheduled> schedule_;
  std::vector<Kinematics> history_;  // a ring, newest at head_, for the GNSS latency
  std::size_t head_ = 0, stored_ = 0;
  std::uint64_t dropped_ = 0;
  Values values_;  // workspace, reserved once
};

}  // namespace aras::ridesim
