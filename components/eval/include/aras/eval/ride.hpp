// A recorded ride in core types: what the evaluation reads from one log (aras-record's MCAP),
// each series in time order. Times are header stamps in seconds, the clock the nodes ran on:
// simulated time in the ride simulator, CLOCK_MONOTONIC of the ECU on the vehicle.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aras/hmi/hmi_manager.hpp"
#include "aras/warning/level_filter.hpp"

namespace aras::eval {

using hmi::ArasFunction;
using warning::WarningLevel;

// aras/state/vehicle: what fusion estimates.
struct MotionSample {
  double time = 0.0;     // [s]
  double speed = 0.0;    // forward speed [m/s]
  double accel_x = 0.0;  // longitudinal acceleration [m/s^2]
};

// aras/sensor/vehicle: what the rider does, as the vehicle measures it.
struct RiderInputSample {
  double time = 0.0;                  // [s]
  double throttle = 0.0;              // 0 closed to 1 wide open [-]
  double front_brake_pressure = 0.0;  // [Pa]
};

// aras/warning: one function's level.
struct WarningSample {
  double time = 0.0;  // [s]
  ArasFunction function = ArasFunction::kCurveWarning;
  WarningLevel level = WarningLevel::kUnavailable;
  double distance_to_event = -1.0;  // -1: no hazard ahead [m]
  double time_to_event = -1.0;      // -1: no hazard ahead [s]
  std::string reason;               // [-]
};

enum class PlanStatus { kOk, kDegraded, kFailed };
const char* to_string(PlanStatus status);  // "ok", "degraded", "failed"

// aras/cw/preview: one preview manoeuvre, node i at arc length s[i]; the sequences have one
// length. Signs as idl/cw.idl (ISO 8855).
struct PreviewPlan {
  double time = 0.0;  // when it was planned (its header stamp) [s]
  PlanStatus status = PlanStatus::kFailed;
  double solve_time = 0.0;        // wall time of the solve [s]
  std::uint32_t iterations = 0;   // [-]
  std::vector<double> s;          // [m]
  std::vector<double> t;          // from the plan's start [s]
  std::vector<double> u;          // forward speed [m/s]
  std::vector<double> a_x;        // [m/s^2]
  std::vector<double> j_x;        // [m/s^3]
  std::vector<double> omega_psi;  // yaw rate [rad/s]
  std::vector<double> phi;        // roll, + leaning right [rad]
};

// aras/sim/truth: what really happened, when the ride was simulated.
struct TruthSample {
  double time = 0.0;       // [s]
  double distance = 0.0;   // along the ridden lane centre since the start [m]
  double speed = 0.0;      // [m/s]
  double accel_x = 0.0;    // [m/s^2]
  double curvature = 0.0;  // of the lane centre here, + left [1/m]
};

// One subscription of one component, from its last aras/health sample in the log.
struct InputDeadlines {
  std::string component;              // [-]
  std::string topic;                  // [-]
  std::uint64_t samples = 0;          // received since the component started [-]
  std::uint32_t deadline_misses = 0;  // deadline periods without a sample [-]
  bool stale = false;                 // stale when last reported [-]
};

// What a topic contributed to the log.
struct TopicCount {
  std::string topic;              // [-]
  std::uint64_t messages = 0;     // [-]
  std::uint64_t undecodable = 0;  // payloads that did not decode as the topic's type [-]
};

struct Ride {
  std::string file;                             // the log it was read from
  std::map<std::string, std::string> metadata;  // the recorder's "ride" metadata
  std::vector<MotionSample> motion;
  std::vector<RiderInputSample> rider_inputs;
  std::vector<WarningSample> warnings;
  std::vector<PreviewPlan> plans;
  std::vector<TruthSample> truth;  // empty for a ride on the road
  std::vector<InputDeadlines> deadlines;
  std::vector<TopicCount> topics;
  std::string read_error;  // why reading stopped before the file's end; empty: read whole

  // The HMI setup the ride was made with (metadata "hmi_setup"): off, acceptance, effective;
  // "unknown" when the log does not say.
  std::string setup() const;
};

}  // namespace aras::eval
