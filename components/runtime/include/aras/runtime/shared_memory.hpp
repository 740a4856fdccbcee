// Fast DDS's shared-memory transport (not in the shipped profiles, but a site's own may use it)
// keeps its segments and ports as files in /dev/shm. A process that dies without closing its
// participant (SIGKILL, a crash, the OOM killer) leaves them behind, about 0.5 MB each time, and
// nothing reclaims them: a vehicle whose nodes restart under systemd would fill its RAM-backed
// /dev/shm. Every such file has a lock file "<name>_el" its owner holds
// (flock, exclusive) while it lives, so a lock that can be taken marks files of a dead process.
#pragma once

#include <cstdint>
#include <string>

namespace aras::runtime {

struct StaleSharedMemory {
  std::uint64_t files = 0;  // removed, lock files included [-]
  std::uint64_t bytes = 0;  // their size [B]
};

// Removes the Fast DDS files in `dir` whose owner is dead (what `fastdds shm clean` does). Lock
// files younger than `min_age` are left alone: their owner may be starting and not hold its
// lock yet [s].
StaleSharedMemory remove_stale_shared_memory(const std::string& dir = "/dev/shm",
                                             double min_age = 1.0);

}  // namespace aras::runtime
