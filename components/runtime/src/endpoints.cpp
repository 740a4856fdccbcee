#include "aras/runtime/endpoints.hpp"

#include <algorithm>
#include <utility>

#include "aras/runtime/bus.hpp"
#include "aras/runtime/log.hpp"

namespace aras::runtime {

namespace dds = eprosima::fastdds::dds;

SubscriptionBase::SubscriptionBase(std::string topic, const Clock& clock, double startup_timeout,
                                   double deadline, double window, bool hold,
                                   std::function<void()> wake)
    : clock_(clock),
      monitor_(std::move(topic), clock.now_ns(), startup_timeout, deadline),
      tracker_(window),
      hold_(hold),
      wake_(std::move(wake)) {
  // Keyed topics with a deadline name their silent instances; decided once, not per loop.
  if (const TopicInfo* info = find_bus_topic(monitor_.topic());
      info != nullptr && !info->key.empty() && info->deadline > 0.0) {
    silent_after_ns_ = static_cast<std::uint64_t>(s_to_ns(info->deadline));
  }
}

// DDS listener threads record, the node thread applies.

void SubscriptionBase::on_data_available(dds::DataReader*) {
  data_.store(true);
  pending_.store(true);
  wake_();
}

void SubscriptionBase::on_requested_deadline_missed(
    dds::DataReader*, const dds::RequestedDeadlineMissedStatus& status) {
  missed_.fetch_add(static_cast<std::uint32_t>(status.total_count_change));
  pending_.store(true);
  wake_();
}

void SubscriptionBase::on_liveliness_changed(dds::DataReader*,
                                             const dds::LivelinessChangedStatus& status) {
  alive_writers_.store(status.alive_count);
  writers_changed_.store(true);
  pending_.store(true);
  wake_();
}

void SubscriptionBase::on_subscription_matched(dds::DataReader*,
                                               const dds::SubscriptionMatchedStatus& status) {
  matched_writers_.store(status.current_count);
  writers_changed_.store(true);
  pending_.store(true);
  wake_();
}

bool SubscriptionBase::process() {
  if (!pending_.exchange(false)) return false;
  if (writers_changed_.exchange(false)) {
    // A writer counts once it is matched and its liveliness is asserted; either going away
    // (lease expiry of a killed process, or an orderly unmatch) loses it.
    const std::int32_t live = std::min(alive_writers_.load(), matched_writers_.load());
    monitor_.on_writers(static_cast<std::uint32_t>(std::max(live, 0)));
  }
  // Misses first: samples taken in the same pass arrived after them and make the input fresh.
  if (const std::uint32_t missed = missed_.exchange(0); missed > 0) {
    monitor_.on_deadline_missed(missed);
  }
  if (data_.exchange(false)) take_samples();
  return true;
}

std::string SubscriptionBase::why_stale() const {
  const InputStatus now = status();
  return now.stale ? now.reason : std::string();
}

std::vector<std::string> SubscriptionBase::silent_instances() const {
  if (silent_after_ns_ == 0) return {};
  return tracker_.silent(clock_.now_ns(), silent_after_ns_);
}

void SubscriptionBase::accepted(const std::string& instance, const std::string& writer_id,
                                const std::string& source) {
  const std::uint64_t now = clock_.now_ns();
  monitor_.on_sample(now);
  tracker_.on_sample(instance, writer_id, source, now);
  monitor_.on_conflict(tracker_.conflict(now));
}

void SubscriptionBase::received(const std::string& source, std::uint64_t sequence_number) {
  auto& last = received_[source];
  last = std::max(last, sequence_number);
}

bool SubscriptionBase::owned(const std::string& instance, const std::string& writer_id,
                             const std::string& source) {
  std::string why;
  if (owners_->may_write(writer_id, instance, why)) return true;
  ++refused_;
  if (refused_writers_.insert(writer_id).second) {
    log(LogLevel::kWarning, topic() + ": refused samples of instance " +
                                (instance.empty() ? std::string("\"\"") : instance) + " from " +
                                (source.empty() ? std::string("an unnamed source") : source) +
                                ": " + why);
  }
  return false;
}

void PublisherBase::refuse_other_instance(const std::string& instance) {
  if (std::exchange(refused_other_instance_, true)) return;
  log(LogLevel::kError, topic_ + ": " + source_ + "'s writer owns instance " + owned_instance_ +
                            ", not " + instance + ": sample not sent");
}

bool SubscriptionBase::has_all(const StepMarks& marks, std::string& waiting) const {
  for (const WriterMark& mark : marks.on_topic(topic())) {
    if (mark.sequence_number == 0) continue;
    const auto found = received_.find(mark.source);
    if (found == received_.end() || found->second < mark.sequence_number) {
      waiting = topic() + " #" + std::to_string(mark.sequence_number) + " from " + mark.source;
      return false;
    }
  }
  return true;
}

}  // namespace aras::runtime
