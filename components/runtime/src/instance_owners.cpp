#include "aras/runtime/instance_owners.hpp"

#include <algorithm>

namespace aras::runtime {

namespace {
constexpr std::uint64_t kForgetGoneAfterNs = 10'000'000'000;  // [ns]
}  // namespace

void InstanceOwners::announced(const std::string& writer_id, std::vector<std::string> partitions) {
  std::lock_guard<std::mutex> lock(mutex_);
  writers_[writer_id] = Writer{std::move(partitions), 0};
}

void InstanceOwners::gone(const std::string& writer_id, std::uint64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = writers_.begin(); it != writers_.end();) {
    const bool long_gone =
        it->second.gone_ns != 0 && now_ns - it->second.gone_ns > kForgetGoneAfterNs;
    it = long_gone ? writers_.erase(it) : std::next(it);
  }
  if (const auto found = writers_.find(writer_id); found != writers_.end()) {
    found->second.gone_ns = std::max<std::uint64_t>(now_ns, 1);
  }
}

bool InstanceOwners::may_write(const std::string& writer_id, const std::string& instance,
                               std::string& why) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = writers_.find(writer_id);
  if (found == writers_.end()) {
    why = "its writer was never announced";
    return false;
  }
  const auto& partitions = found->second.partitions;
  if (std::find(partitions.begin(), partitions.end(), instance) != partitions.end()) return true;
  const bool default_only =
      std::all_of(partitions.begin(), partitions.end(), [](const auto& p) { return p.empty(); });
  if (default_only && !secured_) return true;
  std::string named;
  for (const auto& p : partitions) {
    if (!p.empty()) named += (named.empty() ? "" : ", ") + p;
  }
  why = named.empty() ? "its writer owns no instance (default partition only, on a secured bus)"
                      : "its writer owns " + named;
  return false;
}

}  // namespace aras::runtime
