// Who may write which instance of a keyed topic (aras/warning, aras/health, aras/clock/ack).
//
// DDS-Security grants topics, not instances: any identity allowed aras/warning could write the
// curve warning's instance. So each writer of a keyed topic owns one instance and publishes,
// besides the default partition (where readers that know nothing of this still match it), in the
// DDS partition named after that instance (bus::instance_of: "cw", "ARAS_FUNCTION_CURVE_WARNING").
// The project's permissions grant each identity the partitions of its own instances alone, for
// local and remote writers alike; a reader then takes a sample only from a writer whose
// partitions name the sample's instance. Fast DDS announces a writer (its partitions included)
// before it matches it, so the writer of every sample a reader takes is known here.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace aras::runtime {

class InstanceOwners {
 public:
  // `secured`: the bus runs DDS-Security. Off it, a writer in the default partition alone (a
  // replayer, a tool or another supplier's process) may write any instance, as before
  // partitions; on it no grant allows that.
  explicit InstanceOwners(bool secured) : secured_(secured) {}

  // Discovery threads: a writer of a keyed topic announced (or changed), or gone. `writer_id`
  // is runtime::writer_id's form of its GUID; `now_ns` any monotonic clock [ns].
  void announced(const std::string& writer_id, std::vector<std::string> partitions);
  void gone(const std::string& writer_id, std::uint64_t now_ns);

  // Any thread: whether the writer `writer_id` may write `instance`; else `why` says why not.
  bool may_write(const std::string& writer_id, const std::string& instance, std::string& why) const;

 private:
  struct Writer {
    std::vector<std::string> partitions;
    std::uint64_t gone_ns = 0;  // 0 while announced [ns]
  };
  bool secured_;
  mutable std::mutex mutex_;
  // A writer gone is kept a while: its last samples may still wait in a reader's history.
  std::map<std::string, Writer> writers_;
};

}  // namespace aras::runtime
