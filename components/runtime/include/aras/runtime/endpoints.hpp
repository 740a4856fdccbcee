// Typed writers and readers of bus topics, as a Node creates them.
//
// A Publisher stamps every sample with the node's clock (or an explicit stamp) and numbers it.
// A Subscription is fed by DDS listener threads that only record what happened and wake the
// node; the node's thread then takes the samples. In wall time they go to the callback at once
// (coalesced: a keep-last-1 reader read late yields only its newest sample); in simulated time
// they are held until the node runs the step they belong to, which delivers them in order, and
// in lockstep only those published before that step.
#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "aras/bus/instances.hpp"  // generated from idl/bus.yaml
#include "aras/runtime/clock.hpp"
#include "aras/runtime/health.hpp"
#include "aras/runtime/instance_owners.hpp"
#include "aras/runtime/lockstep.hpp"

namespace aras::runtime {

// Counts what a writer offers; Fast DDS 2.9.1 needs a listener on every writer that has a finite
// deadline, or it crashes when the deadline fires.
class WriterListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override {
    missed_.fetch_add(static_cast<std::uint32_t>(status.total_count_change));
  }
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
    readers_.store(static_cast<std::uint32_t>(status.current_count));
  }
  std::uint32_t deadline_misses() const { return missed_.load(); }
  std::uint32_t readers() const { return readers_.load(); }

 private:
  std::atomic<std::uint32_t> missed_{0};
  std::atomic<std::uint32_t> readers_{0};
};

// The untyped half of a writer: what lockstep acknowledgements report of it.
class PublisherBase {
 public:
  // `owned_instance`: a keyed topic's writer writes that instance alone (instance_owners.hpp);
  // empty: any (an unkeyed topic, the replayer's).
  PublisherBase(eprosima::fastdds::dds::DataWriter* writer,
                std::unique_ptr<WriterListener> listener, std::string source, std::string topic,
                const Clock& clock, std::string owned_instance = {})
      : writer_(writer),
        listener_(std::move(listener)),
        source_(std::move(source)),
        topic_(std::move(topic)),
        owned_instance_(std::move(owned_instance)),
        clock_(clock) {}
  virtual ~PublisherBase() = default;

  const std::string& topic() const { return topic_; }
  const std::string& source() const { return source_; }
  // The instances this writer published (key values, "" for an unkeyed topic).
  const std::set<std::string>& instances() const { return instances_; }
  std::uint64_t last_sequence_number() const { return sequence_number_; }
  // Lockstep: this writer's last sample so far, as readers identify it.
  virtual std::vector<WriterMark> marks() const { return {{source_, topic_, sequence_number_}}; }
  std::uint32_t matched_readers() const { return listener_->readers(); }
  eprosima::fastdds::dds::DataWriter* writer() { return writer_; }

 protected:
  template <class Sample>
  bool write(Sample& sample, std::uint64_t stamp_ns) {
    if (const std::string instance = bus::instance_of(sample); !instances_.count(instance)) {
      // Readers would refuse it: its writer's partition names another instance.
      if (!owned_instance_.empty() && instance != owned_instance_) {
        refuse_other_instance(instance);
        return false;
      }
      instances_.insert(instance);
    }
    auto& header = sample.header();
    header.stamp_ns(stamp_ns);
    header.sequence_number(++sequence_number_);
    header.source(source_);
    return writer_->write(&sample);
  }

  void refuse_other_instance(const std::string& instance);  // logs the first

  eprosima::fastdds::dds::DataWriter* writer_;
  std::unique_ptr<WriterListener> listener_;
  std::string source_;
  std::string topic_;
  std::string owned_instance_;
  bool refused_other_instance_ = false;
  const Clock& clock_;
  std::uint64_t sequence_number_ = 0;
  std::set<std::string> instances_;
};

// A writer of one bus topic.
template <class PubSubType>
class Publisher final : public PublisherBase {
 public:
  using Sample = typename PubSubType::type;
  using PublisherBase::PublisherBase;

  // Stamped with the node's clock now: a reused sample never goes out with an old stamp.
  bool publish(Sample& sample) { return write(sample, clock_.now_ns()); }
  // Stamped with the instant the data is valid for, e.g. the state a road ahead was matched
  // from [ns, the node's clock].
  bool publish(Sample& sample, std::uint64_t stamp_ns) { return write(sample, stamp_ns); }
};

// The untyped half of a subscription.
class SubscriptionBase : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `hold`: simulated time, samples wait for deliver(); `deadline` [s] > 0: judged by the
  // monitor on the node's clock instead of by DDS deadline events.
  // `window` [s]: how recently a writer must have published an instance to count as its live
  // writer (two at once are a conflict).
  SubscriptionBase(std::string topic, const Clock& clock, double startup_timeout, double deadline,
                   double window, bool hold, std::function<void()> wake);
  ~SubscriptionBase() override = default;

  const std::string& topic() const { return monitor_.topic(); }
  const InputMonitor& monitor() const { return monitor_; }
  InputMonitor& monitor() { return monitor_; }
  InputStatus status() const { return monitor_.status(clock_.now_ns()); }
  bool fresh() const { return monitor_.fresh(clock_.now_ns()); }
  // Since the last sample, or since start if none [s].
  double age() const { return status().age; }
  // Why the input is not to be used; empty when it is fresh.
  std::string why_stale() const;
  // Each instance (each key value of a keyed topic, the one of an unkeyed topic) on its own: who
  // wrote it last, how old it is, how many writers publish it.
  std::vector<InstanceTracker::Instance> instances() const {
    return tracker_.instances(clock_.now_ns());
  }
  // Keyed topics with a deadline: the instances whose last sample is older than it.
  std::vector<std::string> silent_instances() const;
  // Writers matched now (discovered, and not gone: an orderly unmatch or its participant's
  // lease expired) [-]; any thread.
  std::int32_t matched_writers() const { return matched_writers_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override;
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

  // Node thread: apply recorded events and take the samples that arrived (to the callback, or
  // held in simulated time). Returns true if anything happened.
  bool process();
  // Simulated time: deliver the held samples to the callback, in arrival order; with `marks`
  // (lockstep) only those each writer published before the step.
  virtual void deliver(const StepMarks* marks) = 0;
  // Lockstep: every sample `marks` lists on this topic has arrived; else `waiting` names one.
  bool has_all(const StepMarks& marks, std::string& waiting) const;

  // The reader, with the topic and QoS it was made with, so that the node can make it again.
  void attach(eprosima::fastdds::dds::DataReader* reader, eprosima::fastdds::dds::Topic* topic,
              const eprosima::fastdds::dds::DataReaderQos& qos) {
    reader_ = reader;
    dds_topic_ = topic;
    qos_ = qos;
  }
  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }
  eprosima::fastdds::dds::Topic* dds_topic() const { return dds_topic_; }
  const eprosima::fastdds::dds::DataReaderQos& reader_qos() const { return qos_; }
  // Keyed topics: take a sample only from a writer that owns its instance (instance_owners.hpp).
  void check_owners(const InstanceOwners* owners) { owners_ = owners; }
  // Samples refused so far because their writer does not own their instance [-].
  std::uint64_t refused() const { return refused_; }

 protected:
  virtual void take_samples() = 0;
  void received(const std::string& source, std::uint64_t sequence_number);
  // Whether a sample of `instance` (from `source`, as its header says) by `writer_id` may be
  // taken; a refusal is counted, and logged once per writer.
  bool owned(const std::string& instance, const std::string& writer_id, const std::string& source);
  // A sample reaches the component: freshness, instance and writer bookkeeping.
  void accepted(const std::string& instance, const std::string& writer_id,
                const std::string& source);

  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::Topic* dds_topic_ = nullptr;
  eprosima::fastdds::dds::DataReaderQos qos_;
  const Clock& clock_;
  InputMonitor monitor_;
  InstanceTracker tracker_;
  std::uint64_t silent_after_ns_ = 0;  // the topic's deadline if keyed, else 0: not judged [ns]
  bool hold_;
  const InstanceOwners* owners_ = nullptr;

 private:
  std::function<void()> wake_;
  std::map<std::string, std::uint64_t> received_;  // per source: highest sequence number taken
  std::uint64_t refused_ = 0;
  std::set<std::string> refused_writers_;  // logged once each
  std::atomic<bool> pending_{false};
  std::atomic<bool> data_{false};
  std::atomic<std::uint32_t> missed_{0};
  std::atomic<std::int32_t> alive_writers_{0};
  std::atomic<std::int32_t> matched_writers_{0};
  std::atomic<bool> writers_changed_{false};
};

// A writer's identity, unique per writer on the domain: its GUID's 16 bytes, as discovery
// announces it and as a reader's samples name it (their publication handle).
inline std::string writer_id(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::string id(16, '\0');
  std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, id.begin());
  std::copy(guid.entityId.value, guid.entityId.value + 4, id.begin() + 12);
  return id;
}

inline std::string writer_id(const eprosima::fastdds::dds::SampleInfo& info) {
  return writer_id(eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle));
}

// A reader of one bus topic and the handle a component keeps of its input: the newest sample,
// its age, why it is stale, its instances.
template <class PubSubType>
class Subscription final : public SubscriptionBase {
 public:
  using Sample = typename PubSubType::type;
  using Callback = std::function<void(const Sample&)>;

  Subscription(std::string topic, const Clock& clock, double startup_timeout, double deadline,
               double window, bool hold, std::function<void()> wake, Callback on_sample)
      : SubscriptionBase(std::move(topic), clock, startup_timeout, deadline, window, hold,
                         std::move(wake)),
        on_sample_(std::move(on_sample)) {}

  // The newest sample delivered, nullptr before the first.
  const Sample* latest() const { return have_latest_ ? &latest_ : nullptr; }
  // Its writer's component (Header::source), empty before the first sample.
  std::string writer() const { return have_latest_ ? latest_.header().source() : std::string(); }

  void deliver(const StepMarks* marks) override {
    const std::string& name = topic();
    std::deque<std::pair<Sample, std::string>> later;
    for (auto& [sample, id] : held_) {
      const auto& header = sample.header();
      if (marks != nullptr &&
          !marks->published_before(header.source(), name, header.sequence_number())) {
        later.emplace_back(std::move(sample), std::move(id));
        continue;
      }
      use(sample, id);
    }
    held_.swap(later);
  }

 private:
  void take_samples() override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string id = writer_id(info);
      if (owners_ != nullptr && !owned(bus::instance_of(sample_), id, sample_.header().source()))
        continue;
      if (hold_) {
        received(sample_.header().source(), sample_.header().sequence_number());
        held_.emplace_back(sample_, id);
        continue;
      }
      use(sample_, id);
    }
  }

  // `sample` is spent: swapped into latest_ rather than copied, so that no sample is copied on
  // its way to the component and both buffers keep their capacity.
  void use(Sample& sample, const std::string& id) {
    accepted(bus::instance_of(sample), id, sample.header().source());
    std::swap(latest_, sample);
    have_latest_ = true;
    if (on_sample_) on_sample_(latest_);
  }

  Callback on_sample_;
  Sample sample_;  // reused: no allocation per sample for fixed-size types
  Sample latest_;
  bool have_latest_ = false;
  std::deque<std::pair<Sample, std::string>> held_;  // simulated time: taken, not yet delivered
};

template <class PubSubType>
using Input = Subscription<PubSubType>;

}  // namespace aras::runtime
