// Lockstep time without DDS: the bookkeeping that makes a multi-process run deterministic.
//
// The clock owner publishes step k only when every participant has acknowledged step k-1, and
// the step carries every writer's last sequence number so far (its marks). A participant runs
// step k only once it has received exactly those samples, and delivers to its callbacks nothing
// newer: a faster peer's step-k output waits for step k+1. So every node sees, at every step,
// the same samples in the same order, whatever the machine's load or the processes' speed.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace aras::runtime {

struct WriterMark {
  std::string source;                 // the writer's component (Header::source) [-]
  std::string topic;                  // [-]
  std::uint64_t sequence_number = 0;  // its last sample so far [-]
};

// The marks of one step, for lookups by writer.
class StepMarks {
 public:
  StepMarks() = default;
  explicit StepMarks(const std::vector<WriterMark>& marks);

  // Whether a sample belongs before this step: its writer published it before the step, or the
  // writer is no lockstep participant's (its samples are delivered as they come). Every
  // participant lists all its writers, those with nothing published yet at 0, so that a faster
  // peer's first sample cannot slip into the step before it.
  bool published_before(const std::string& source, const std::string& topic,
                        std::uint64_t sequence_number) const;
  // This step's marks on one topic.
  std::vector<WriterMark> on_topic(const std::string& topic) const;

 private:
  std::map<std::pair<std::string, std::string>, std::uint64_t> last_;
};

// The owner's side: who takes part and which step each has finished.
class LockstepBarrier {
 public:
  // `expected`: the participants the run waits for before its first step.
  explicit LockstepBarrier(std::vector<std::string> expected);

  // The owner publishes `step`: a participant that joins from now on takes part from the next.
  void begin(std::uint64_t step) { current_ = step; }
  // A participant's ack of `step` (0 = joining) with its writers' marks.
  void on_ack(const std::string& participant, std::uint64_t step,
              const std::vector<WriterMark>& published);

  // The expected participants that have not joined yet.
  std::vector<std::string> not_joined() const;
  // The participants that take part in `step` and have not acknowledged it yet.
  std::vector<std::string> not_done(std::uint64_t step) const;
  // Every participant's latest marks.
  std::vector<WriterMark> marks() const;
  const std::set<std::string>& participants() const { return participants_; }

 private:
  std::vector<std::string> expected_;
  std::set<std::string> participants_;
  std::uint64_t current_ = 0;                                 // the step published last
  std::map<std::string, std::uint64_t> joined_at_;            // first step taken part in
  std::map<std::string, std::uint64_t> done_;                 // last acknowledged step
  std::map<std::string, std::vector<WriterMark>> published_;  // from the last ack
};

// "a, b and c" for messages that name participants.
std::string join_names(const std::vector<std::string>& names);

}  // namespace aras::runtime
