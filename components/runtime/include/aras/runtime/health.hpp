// Freshness of a node's inputs and the node's health state, without DDS: the node runtime feeds
// these from its DDS listeners, and unit tests feed them directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aras::runtime {

enum class HealthState { kStarting, kOk, kDegraded, kFault };

std::string_view to_string(HealthState state);

struct InputStatus {
  std::string topic;
  bool received = false;              // a sample arrived since start
  bool stale = true;                  // not to be used: see reason
  double age = 0.0;                   // since the last sample, or since start if none [s]
  std::uint64_t samples = 0;          // samples received [-]
  std::uint32_t deadline_misses = 0;  // deadline periods without a sample [-]
  std::uint32_t writers = 0;          // live matched writers [-]
  std::string reason;                 // why stale, empty when fresh
};

// One subscribed topic. A DDS reader's deadline timer only starts with the first sample, so a
// topic that never arrives is declared stale by the start-up timeout instead.
class InputMonitor {
 public:
  InputMonitor(std::string topic, std::uint64_t start_ns, double startup_timeout);

  void on_sample(std::uint64_t now_ns);
  // A deadline period passed without a sample (DDS on_requested_deadline_missed).
  void on_deadline_missed(std::uint32_t missed_periods);
  // Live matched writers changed (liveliness or matching); 0 after a writer existed = lost.
  void on_writers(std::uint32_t alive_writers);

  InputStatus status(std::uint64_t now_ns) const;
  bool fresh(std::uint64_t now_ns) const { return !status(now_ns).stale; }
  const std::string& topic() const { return status_.topic; }

 private:
  InputStatus status_;
  std::uint64_t start_ns_;
  std::uint64_t last_sample_ns_ = 0;
  double startup_timeout_;  // [s]
  bool missed_since_sample_ = false;
  bool had_writer_ = false;
};

struct HealthReport {
  HealthState state = HealthState::kStarting;
  std::string reason;
};

// The node's state: the component's own verdict, overridden by stale inputs (DEGRADED) and by
// inputs still awaited within their start-up timeout (STARTING).
HealthReport assess_health(HealthState component_state, const std::string& component_reason,
                           const std::vector<InputStatus>& inputs);

}  // namespace aras::runtime
