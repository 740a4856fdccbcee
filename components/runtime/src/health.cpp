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

InputMonitor::InputMonitor(std::string topic, std::uint64_t start_ns, double startup_timeout)
    : start_ns_(start_ns), startup_timeout_(startup_timeout) {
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
  } else if (had_writer_ && out.writers == 0) {
    out.stale = true;
    out.reason = "writer lost";
  } else if (missed_since_sample_) {
    out.stale = true;
    out.reason = "deadline missed";
  } else {
    out.stale = false;
    out.reason.clear();
  }
  return out;
}

HealthReport assess_health(HealthState component_state, const std::string& component_reason,
                           const std::vector<InputStatus>& inputs) {
  if (component_state == HealthState::kFault) return {HealthState::kFault, component_reason};
  std::string stale;
  bool awaiting = false;
  for (const auto& input : inputs) {
    if (input.stale) {
      stale += (stale.empty() ? "" : "; ") + input.topic + ": " + input.reason;
    } else if (!input.received) {
      awaiting = true;
    }
  }
  if (!stale.empty()) return {HealthState::kDegraded, stale};
  if (awaiting) return {HealthState::kStarting, "awaiting inputs"};
  return {component_state, component_reason};
}

}  // namespace aras::runtime
