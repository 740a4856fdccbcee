#include "aras/runtime/clock.hpp"

#include <ctime>

namespace aras::runtime {

namespace {

std::uint64_t read(clockid_t id) {
  timespec now{};
  clock_gettime(id, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(now.tv_nsec);
}

}  // namespace

std::uint64_t monotonic_ns() { return read(CLOCK_MONOTONIC); }
std::uint64_t realtime_ns() { return read(CLOCK_REALTIME); }

bool parse_clock_mode(const std::string& text, ClockMode& mode) {
  if (text == "wall") {
    mode = ClockMode::kWall;
  } else if (text == "sim") {
    mode = ClockMode::kSim;
  } else if (text == "lockstep") {
    mode = ClockMode::kLockstep;
  } else {
    return false;
  }
  return true;
}

const char* to_string(ClockMode mode) {
  switch (mode) {
    case ClockMode::kWall:
      return "wall";
    case ClockMode::kSim:
      return "sim";
    case ClockMode::kLockstep:
      return "lockstep";
    case ClockMode::kOwner:
      return "owner";
  }
  return "unknown";
}

void Clock::advance_to(std::uint64_t time_ns) {
  if (time_ns > sim_ns_.load()) sim_ns_.store(time_ns);
}

std::uint64_t next_on_grid(std::uint64_t now_ns, std::int64_t period_ns) {
  const auto period = static_cast<std::uint64_t>(period_ns > 0 ? period_ns : 1);
  return (now_ns / period + 1) * period;
}

}  // namespace aras::runtime
