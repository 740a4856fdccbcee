#include "aras/runtime/lockstep.hpp"

#include <algorithm>

namespace aras::runtime {

StepMarks::StepMarks(const std::vector<WriterMark>& marks) {
  for (const auto& mark : marks) {
    auto& last = last_[{mark.source, mark.topic}];
    last = std::max(last, mark.sequence_number);
  }
}

bool StepMarks::published_before(const std::string& source, const std::string& topic,
                                 std::uint64_t sequence_number) const {
  const auto found = last_.find({source, topic});
  return found == last_.end() || sequence_number <= found->second;
}

std::vector<WriterMark> StepMarks::on_topic(const std::string& topic) const {
  std::vector<WriterMark> out;
  for (const auto& [writer, last] : last_) {
    if (writer.second == topic) out.push_back({writer.first, writer.second, last});
  }
  return out;
}

LockstepBarrier::LockstepBarrier(std::vector<std::string> expected)
    : expected_(std::move(expected)) {}

void LockstepBarrier::on_ack(const std::string& participant, std::uint64_t step,
                             const std::vector<WriterMark>& published) {
  if (participants_.insert(participant).second) joined_at_[participant] = current_ + 1;
  auto& done = done_[participant];
  // Acks are reliable but a joining node repeats its join: never go back.
  if (step < done) return;
  done = step;
  published_[participant] = published;
}

std::vector<std::string> LockstepBarrier::not_joined() const {
  std::vector<std::string> out;
  for (const auto& name : expected_) {
    if (!participants_.count(name)) out.push_back(name);
  }
  return out;
}

std::vector<std::string> LockstepBarrier::not_done(std::uint64_t step) const {
  std::vector<std::string> out;
  for (const auto& name : participants_) {
    if (joined_at_.at(name) > step) continue;
    const auto found = done_.find(name);
    if (found == done_.end() || found->second < step) out.push_back(name);
  }
  return out;
}

std::vector<WriterMark> LockstepBarrier::marks() const {
  std::vector<WriterMark> out;
  for (const auto& [participant, published] : published_) {
    out.insert(out.end(), published.begin(), published.end());
  }
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace aras::runtime
