// Time as an interface. Every node has one Clock: its timers, header stamps, input freshness,
// hold times and health all read it. Wall time is CLOCK_MONOTONIC (intervals that never jump)
// with CLOCK_REALTIME beside it in aras/health so that logs can be placed in calendar time;
// simulated time is the clock owner's, from aras/clock.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

namespace aras::runtime {

// CLOCK_MONOTONIC [ns]: the time base of every Header::stamp_ns on one ECU in wall mode.
std::uint64_t monotonic_ns();
// CLOCK_REALTIME [ns since 1970]: calendar time, for logs only (it may jump).
std::uint64_t realtime_ns();

inline double ns_to_s(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }
inline std::int64_t s_to_ns(double s) { return static_cast<std::int64_t>(s * 1e9); }

enum class ClockMode {
  kWall,      // CLOCK_MONOTONIC; DDS deadlines decide staleness
  kSim,       // the time of aras/clock, at whatever rate its owner runs it
  kLockstep,  // as kSim, and the owner waits for this node's ack of every step
  kOwner,     // this process runs the simulated clock (chosen by the program, not by config)
};

// "wall", "sim", "lockstep" (the modes a configuration chooses); false for anything else.
bool parse_clock_mode(const std::string& text, ClockMode& mode);
const char* to_string(ClockMode mode);

class Clock {
 public:
  explicit Clock(ClockMode mode = ClockMode::kWall) : mode_(mode) {}

  ClockMode mode() const { return mode_; }
  bool simulated() const { return mode_ != ClockMode::kWall; }
  // Wall: CLOCK_MONOTONIC. Simulated: the current step's time, 0 before the first step [ns].
  std::uint64_t now_ns() const { return simulated() ? sim_ns_.load() : monotonic_ns(); }
  double now() const { return ns_to_s(static_cast<std::int64_t>(now_ns())); }

  // Simulated modes: the step that now runs (never backwards).
  void advance_to(std::uint64_t time_ns);

 private:
  ClockMode mode_;
  std::atomic<std::uint64_t> sim_ns_{0};
};

// The first instant after `now_ns` on the grid of `period_ns` counted from 0: simulated timers
// tick at the same instants whenever their node joined, so a run does not depend on start order.
std::uint64_t next_on_grid(std::uint64_t now_ns, std::int64_t period_ns);

}  // namespace aras::runtime
