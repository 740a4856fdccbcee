#include "aras/runtime/shared_memory.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <vector>

namespace aras::runtime {

namespace {

constexpr const char* kPrefix = "fastrtps_";
constexpr const char* kLockSuffix = "_el";

bool has_suffix(const std::string& name, const std::string& suffix) {
  return name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Removes `path` and adds what it held to `removed`.
void remove_file(const std::string& path, StaleSharedMemory& removed) {
  struct stat info {};
  const bool known = stat(path.c_str(), &info) == 0;
  if (unlink(path.c_str()) != 0) return;
  ++removed.files;
  if (known) removed.bytes += static_cast<std::uint64_t>(info.st_size);
}

}  // namespace

StaleSharedMemory remove_stale_shared_memory(const std::string& dir, double min_age) {
  StaleSharedMemory removed;
  DIR* listing = opendir(dir.c_str());
  if (listing == nullptr) return removed;  // no shared memory on this system: nothing to clean
  std::vector<std::string> locks;
  while (const dirent* entry = readdir(listing)) {
    const std::string name = entry->d_name;
    if (name.rfind(kPrefix, 0) == 0 && has_suffix(name, kLockSuffix)) locks.push_back(name);
  }
  closedir(listing);
  const std::time_t now = std::time(nullptr);
  for (const std::string& lock : locks) {
    const std::string lock_path = dir + "/" + lock;
    struct stat info {};
    if (stat(lock_path.c_str(), &info) != 0 || static_cast<double>(now - info.st_mtime) < min_age)
      continue;
    const int fd = open(lock_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    // Held: its owner lives. Taken: the owner is gone, and holding the lock while removing
    // keeps anyone from adopting the files meanwhile.
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
      remove_file(dir + "/" + lock.substr(0, lock.size() - 3), removed);
      remove_file(lock_path, removed);
      flock(fd, LOCK_UN);
    }
    close(fd);
  }
  return removed;
}

}  // namespace aras::runtime
