// Freshness of a node's inputs and the node's health state, without DDS: the node runtime feeds
// these from its DDS listeners, and unit tests feed them directly.
#pragma once

#include <cstdint>
#include <map>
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
  // Two live writers publish one instance (two nodes of one function started by mistake): the
  // input cannot be trusted at all, so the node is FAULT, not merely DEGRADED [-].
  bool conflict = false;
  std::string reason;  // why stale, empty when fresh
  // Keyed topics: the instances that went silent, no sample within the topic's deadline (their
  // writer was lost or stopped), while others may still arrive: a reader of aras/warning knows
  // which function is gone even though the topic as a whole is fresh.
  std::vector<std::string> silent_instances;
};

// One subscribed topic. A DDS reader's deadline timer only starts with the first sample, so a
// topic that never arrives is declared stale by the start-up timeout instead. In wall time the
// DDS deadline events decide staleness; in simulated time they would fire on the wrong clock, so
// the monitor judges the age of the last sample against the topic's deadline itself.
class InputMonitor {
 public:
  // `deadline` [s] > 0 makes the monitor judge ages itself (simulated time); 0 leaves it to
  // on_deadline_missed().
  InputMonitor(std::string topic, std::uint64_t start_ns, double startup_timeout,
               double deadline = 0.0);

  // Simulated time: the run's first step, from which the start-up timeout counts.
  void restart(std::uint64_t start_ns) { start_ns_ = start_ns; }
  void on_sample(std::uint64_t now_ns);
  // A deadline period passed without a sample (DDS on_requested_deadline_missed).
  void on_deadline_missed(std::uint32_t missed_periods);
  // Live matched writers changed (liveliness or matching); 0 after a writer existed = lost.
  void on_writers(std::uint32_t alive_writers);
  // Two live writers of one instance, named in `reason`; empty when that has ended.
  void on_conflict(const std::string& reason) { conflict_ = reason; }

  InputStatus status(std::uint64_t now_ns) const;
  bool fresh(std::uint64_t now_ns) const { return !status(now_ns).stale; }
  const std::string& topic() const { return status_.topic; }

 private:
  InputStatus status_;
  std::uint64_t start_ns_;
  std::uint64_t last_sample_ns_ = 0;
  double startup_timeout_;  // [s]
  double deadline_;         // judged here when > 0 [s]
  bool missed_since_sample_ = false;
  bool had_writer_ = false;
  std::string conflict_;
};

// Who publishes which instance of a topic: a reader's view, to tell each instance's freshness and
// to notice two live writers of one instance (their samples interleave, sequence numbers repeat).
class InstanceTracker {
 public:
  // `window` [s]: a writer that published an instance within it is live for that instance.
  explicit InstanceTracker(double window) : window_ns_(static_cast<std::uint64_t>(window * 1e9)) {}

  // A sample of `instance` ("" for an unkeyed topic) from writer `writer_id` (any id unique per
  // writer), whose component is `source`.
  void on_sample(const std::string& instance, const std::string& writer_id,
                 const std::string& source, std::uint64_t now_ns);

  struct Instance {
    std::string instance;       // the key's value, "" for an unkeyed topic [-]
    std::string writer;         // component of its last sample's writer [-]
    double age = 0.0;           // since its last sample [s]
    std::uint32_t writers = 0;  // writers that published it within the window [-]
  };
  std::vector<Instance> instances(std::uint64_t now_ns) const;
  // The instances whose last sample is older than `deadline_ns`; empty (no allocation) when none.
  std::vector<std::string> silent(std::uint64_t now_ns, std::uint64_t deadline_ns) const;
  // "two live writers of instance X: a and b"; empty when every instance has at most one.
  std::string conflict(std::uint64_t now_ns) const;

 private:
  struct Writer {
    std::string source;
    std::uint64_t last_ns = 0;
  };
  struct State {
    std::string last_source;
    std::uint64_t last_ns = 0;
    std::map<std::string, Writer> writers;  // by writer id
  };
  std::uint64_t window_ns_;
  std::map<std::string, State> states_;  // by instance
};

struct HealthReport {
  HealthState state = HealthState::kStarting;
  std::string reason;
};

// The node's state: the component's own verdict, overridden by stale inputs (DEGRADED, the
// component's DEGRADED reason first, then the stale inputs) and by inputs still awaited within
// their start-up timeout (STARTING).
HealthReport assess_health(HealthState component_state, const std::string& component_reason,
                           const std::vector<InputStatus>& inputs);

}  // namespace aras::runtime
