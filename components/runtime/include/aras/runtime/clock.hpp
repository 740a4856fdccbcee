#pragma once

#include <cstdint>

namespace aras::runtime {

// CLOCK_MONOTONIC [ns]: the time base of every Header::stamp_ns on one ECU.
std::uint64_t monotonic_ns();

inline double ns_to_s(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }
inline std::int64_t s_to_ns(double s) { return static_cast<std::int64_t>(s * 1e9); }

}  // namespace aras::runtime
