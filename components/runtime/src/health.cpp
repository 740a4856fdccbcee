#include "aras/runtime/health.hpp"

#include <cstdio>

#include "aras/runtime/clock.hpp"

namespace aras::runtime {

std::string_view to_string(HealthState state) {
  switch (state) {
    case HealthState::kStarting:
      return "STARTING";
    case HealthState::kOk:
      return "OK";
    case HealthState::kDegraded:
      return "DEGRADED";
    case HealthState::kFault:
      return "FAULT";
  }
  return "UNKNOWN";
}

InputMonitor::InputMonitor(std::string topic, std::uint64_t start_ns, double startup_timeout,
                           double deadline)
    : start_ns_(start_ns), startup_timeout_(startup_timeout), deadline_(deadline) {
  status_.topic = std::move(topic);
}

void InputMonitor::on_sample(std::uint64_t now_ns) {
  status_.received = true;
  ++status_.samples;
  last_sample_ns_ = now_ns;
  missed_since_sample_ = false;
}

void InputMonitor::on_deadline_missed(std::uint32_t missed_periods) {
  status_.deadline_misses += missed_periods;
  missed_since_sample_ = true;
}

void InputMonitor::on_writers(std::uint32_t alive_writers) {
  status_.writers = alive_writers;
  if (alive_writers > 0) had_writer_ = true;
}

InputStatus InputMonitor::status(std::uint64_t now_ns) const {
  InputStatus out = status_;
  const std::uint64_t since = out.received ? last_sample_ns_ : start_ns_;
  out.age = now_ns > since ? ns_to_s(static_cast<std::int64_t>(now_ns - since)) : 0.0;
  char text[96];
  if (!out.received) {
    out.stale = out.age > startup_timeout_;
    std::snprintf(text, sizeof text, "no sample within the %.2f s start-up timeout",
                  startup_timeout_);
    out.reason = out.stale ? text : "awaiting first sample";
  } else if (!conflict_.empty()) {
    out.stale = true;
    out.conflict = true;
    out.reason = conflict_;
  } else if (had_writer_ && out.writers == 0) {
    out.stale = true;
    out.reason = "writer lost";
  } else if (missed_since_sample_ && deadline_ <= 0.0) {
    out.stale = true;
    out.reason = "deadline missed";
  } else if (deadline_ > 0.0 && out.age > deadline_) {
    out.stale = true;
    std::snprintf(text, sizeof text, "deadline missed: no sample within %.3f s", deadline_);
    out.reason = text;
  } else {
    out.stale = false;
    out.reason.clear();
  }
  return out;
}

void InstanceTracker::on_sample(const std::string& instance, const std::string& writer_id,
                                const std::string& source, std::uint64_t now_ns) {
  State& state = states_[instance];
  state.last_source = source;
  state.last_ns = now_ns;
  Writer& writer = state.writers[writer_id];
  writer.source = source;
  writer.last_ns = now_ns;
  // Forget writers long gone, so that a restarted node is not a second writer forever.
  for (auto it = state.writers.begin(); it != state.writers.end();) {
    it = now_ns - it->second.last_ns > 4 * window_ns_ ? state.writers.erase(it) : std::next(it);
  }
}

std::vector<InstanceTracker::Instance> InstanceTracker::instances(std::uint64_t now_ns) const {
  std::vector<Instance> out;
  for (const auto& [name, state] : states_) {
    Instance instance{
        name, state.last_source,
        now_ns > state.last_ns ? ns_to_s(static_cast<std::int64_t>(now_ns - state.last_ns)) : 0.0,
        0};
    for (const auto& [id, writer] : state.writers) {
      if (now_ns - writer.last_ns <= window_ns_) ++instance.writers;
    }
    out.push_back(instance);
  }
  return out;
}

std::vector<std::string> InstanceTracker::silent(std::uint64_t now_ns,
                                                 std::uint64_t deadline_ns) const {
  std::vector<std::string> out;
  for (const auto& [name, state] : states_) {
    if (now_ns > state.last_ns && now_ns - state.last_ns > deadline_ns) out.push_back(name);
  }
  return out;
}

std::string InstanceTracker::conflict(std::uint64_t now_ns) const {
  for (const auto& [name, state] : states_) {
    std::vector<std::string> live;
    for (const auto& [id, writer] : state.writers) {
      if (now_ns - writer.last_ns <= window_ns_) live.push_back(writer.source);
    }
    if (live.size() < 2) continue;
    std::string sources;
    for (std::size_t i = 0; i < live.size(); ++i) sources += (i ? ", " : "") + live[i];
    return std::to_string(live.size()) + " live writers of " +
           (name.empty() ? std::string("the topic") : "instance " + name) + ": " + sources;
  }
  return "";
}

HealthReport assess_health(HealthState component_state, const std::string& component_reason,
                           const std::vector<InputStatus>& inputs) {
  if (component_state == HealthState::kFault) return {HealthState::kFault, component_reason};
  for (const auto& input : inputs) {
    if (input.conflict) return {HealthState::kFault, input.topic + ": " + input.reason};
  }
  std::string stale;
  bool awaiting = false;
  for (const auto& input : inputs) {
    if (input.stale) {
      stale += (stale.empty() ? "" : "; ") + input.topic + ": " + input.reason;
    } else if (!input.received) {
      awaiting = true;
    }
  }
  if (!stale.empty()) {
    // The component's verdict says what the loss means for its output ("UNAVAILABLE: IMU lost").
    if (component_state == HealthState::kDegraded && !component_reason.empty())
      return {HealthState::kDegraded, component_reason + "; " + stale};
    return {HealthState::kDegraded, stale};
  }
  if (awaiting) return {HealthState::kStarting, "awaiting inputs"};
  return {component_state, component_reason};
}

}  // namespace aras::runtime
