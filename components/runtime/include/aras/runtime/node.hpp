// The process side every ARAS node shares: a DDS participant and QoS from the XML profiles in
// config/dds/, typed publishers and subscriptions whose QoS profile is named after the topic,
// input freshness (deadline, start-up timeout, writer loss), health on aras/health, timers, clean
// shutdown on SIGINT/SIGTERM and systemd notification. A node's main() builds one Node, adds its
// publishers, subscriptions and timers, then calls spin(). Every callback runs on the thread that
// calls spin(), so component code needs no locking.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aras/runtime/bus.hpp"
#include "aras/runtime/clock.hpp"
#include "aras/runtime/config.hpp"
#include "aras/runtime/health.hpp"

namespace aras::runtime {

// A node that cannot start (profiles, entities): one line for the user, exit non-zero.
class NodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeOptions {
  std::string component;          // health key and Header::source, e.g. "cw" [-]
  std::string dds_profiles_file;  // Fast DDS XML: the default participant and transports [path]
  // Fast DDS XML: one writer and one reader profile per topic, generated from idl/bus.yaml [path]
  std::string dds_topic_profiles_file;
  // Optional second XML file loaded after the first, holding the participant profile of a real
  // ECU network (config/dds/vehicle_participant.xml); empty = none [path].
  std::string participant_profiles_file;
  std::string participant_profile = "aras_participant";  // participant profile to use [-]
  std::uint32_t domain_id = 0;                           // DDS domain [-], 0..232
  double health_period = 1.0;    // aras/health publication period when nothing changes [s]
  double startup_timeout = 2.0;  // an input with no sample this long after start is stale [s]
};

// Reads the optional `node:` section of a component's YAML (keys dds_profiles,
// dds_topic_profiles, dds_participant_profiles, dds_participant_profile, domain_id,
// health_period, startup_timeout). The environment overrides the DDS choices (ARAS_DDS_PROFILES,
// ARAS_DDS_TOPIC_PROFILES, ARAS_DDS_PARTICIPANT_PROFILES, ARAS_DDS_PARTICIPANT_PROFILE,
// ARAS_DOMAIN_ID) so that tests and each ECU's systemd units can pick them per process.
NodeOptions load_node_options(const ConfigNode& config, const std::string& component);

// The profile files used when neither config nor environment names them: config/dds/ of the
// installation, else of the source tree (participant) and build tree (topics) of this binary.
std::string default_dds_profiles_file();
std::string default_dds_topic_profiles_file();

// Loads the XML profiles and creates a participant named "aras/<component>" from the participant
// profile. Nodes call it through Node; tools that are not nodes (aras-topic) call it directly.
eprosima::fastdds::dds::DomainParticipant* create_participant(
    const NodeOptions& options,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

// Every type the runtime registers goes without its TypeObject and TypeInformation in discovery:
// they crash other Fast DDS 2.9 participants that have not registered our types (see node.cpp).
void without_type_objects(eprosima::fastdds::dds::TypeSupport& support);

class Node;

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

// A writer of one bus topic. publish() stamps the header: sequence number, source and, when the
// caller left it 0, the current monotonic time.
template <class PubSubType>
class Publisher {
 public:
  using Sample = typename PubSubType::type;

  Publisher(eprosima::fastdds::dds::DataWriter* writer, std::unique_ptr<WriterListener> listener,
            std::string source)
      : writer_(writer), listener_(std::move(listener)), source_(std::move(source)) {}

  bool publish(Sample& sample) {
    auto& header = sample.header();
    if (header.stamp_ns() == 0) header.stamp_ns(monotonic_ns());
    header.sequence_number(++sequence_number_);
    header.source(source_);
    return writer_->write(&sample);
  }
  std::uint32_t matched_readers() const { return listener_->readers(); }
  eprosima::fastdds::dds::DataWriter* writer() { return writer_; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
  std::unique_ptr<WriterListener> listener_;
  std::string source_;
  std::uint64_t sequence_number_ = 0;
};

// The untyped half of a subscription: the DDS listener only records what happened and wakes the
// node; the node's thread then drains samples and status (coalesced, so a slow cycle reads only
// the newest sample of a keep-last-1 reader instead of a queue of old ones).
class SubscriptionBase : public eprosima::fastdds::dds::DataReaderListener {
 public:
  SubscriptionBase(std::string topic, std::uint64_t start_ns, double startup_timeout,
                   std::function<void()> wake);
  ~SubscriptionBase() override = default;

  const InputMonitor& monitor() const { return monitor_; }
  InputStatus status() const { return monitor_.status(monotonic_ns()); }
  bool fresh() const { return monitor_.fresh(monotonic_ns()); }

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

  // Node thread: apply recorded events and deliver samples. Returns true if the input's
  // freshness may have changed.
  bool process();
  void attach(eprosima::fastdds::dds::DataReader* reader) { reader_ = reader; }

 protected:
  virtual void take_samples(std::uint64_t now_ns) = 0;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  InputMonitor monitor_;

 private:
  std::function<void()> wake_;
  std::atomic<bool> pending_{false};
  std::atomic<bool> data_{false};
  std::atomic<std::uint32_t> missed_{0};
  std::atomic<std::int32_t> alive_writers_{0};
  std::atomic<std::int32_t> matched_writers_{0};
  std::atomic<bool> writers_changed_{false};
};

template <class PubSubType>
class Subscription final : public SubscriptionBase {
 public:
  using Sample = typename PubSubType::type;
  using Callback = std::function<void(const Sample&)>;

  Subscription(std::string topic, std::uint64_t start_ns, double startup_timeout,
               std::function<void()> wake, Callback on_sample)
      : SubscriptionBase(std::move(topic), start_ns, startup_timeout, std::move(wake)),
        on_sample_(std::move(on_sample)) {}

 private:
  void take_samples(std::uint64_t now_ns) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      monitor_.on_sample(now_ns);
      if (on_sample_) on_sample_(sample_);
    }
  }

  Callback on_sample_;
  Sample sample_;  // reused: no allocation per sample for fixed-size types
};

class Node {
 public:
  explicit Node(NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // A writer of `topic` (aras::bus::kImu ...), with the QoS profile named after it.
  template <class PubSubType>
  Publisher<PubSubType>& advertise(const Topic<PubSubType>& topic) {
    auto listener = std::make_unique<WriterListener>();
    auto* writer = create_writer(std::string(topic.name()), new PubSubType(), listener.get());
    auto publisher =
        std::make_unique<Publisher<PubSubType>>(writer, std::move(listener), options_.component);
    auto& ref = *publisher;
    owned_.push_back(std::shared_ptr<void>(std::move(publisher)));
    return ref;
  }

  // Whether a stale input degrades the node: optional inputs (a gateway forwarding HMI commands
  // that may have no producer) are reported in aras/health but do not change its state.
  enum class Input { kRequired, kOptional };

  // A reader of `topic` with the QoS profile named after it; the callback runs on the spin()
  // thread for every valid sample.
  template <class PubSubType>
  Subscription<PubSubType>& subscribe(const Topic<PubSubType>& topic,
                                      typename Subscription<PubSubType>::Callback on_sample,
                                      Input role = Input::kRequired) {
    const std::string name(topic.name());
    auto subscription = std::make_unique<Subscription<PubSubType>>(
        name, start_ns_, options_.startup_timeout, [this] { wake(); }, std::move(on_sample));
    auto& ref = *subscription;
    create_reader(name, new PubSubType(), subscription.get());
    subscriptions_.push_back(std::move(subscription));
    required_.push_back(role == Input::kRequired);
    return ref;
  }

  // Runs `callback` every `period` seconds on the spin() thread, first after one period.
  void every(double period, std::function<void()> callback);

  // The component's own verdict, merged with input freshness into aras/health.
  void set_health(HealthState state, const std::string& reason);
  // An input sample or frame rejected as bad; reported in aras/health.
  void count_drop() { ++drops_; }
  // Called on the spin() thread whenever an input's freshness or reason changes.
  void on_input_change(std::function<void(const InputStatus&)> callback) {
    on_input_change_ = std::move(callback);
  }

  // Notifies systemd (READY=1, then WATCHDOG=1 if WATCHDOG_USEC is set) and runs until SIGINT,
  // SIGTERM or request_stop(). Returns the process exit code.
  int spin();
  void request_stop();

  const NodeOptions& options() const { return options_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  struct Timer {
    std::int64_t period_ns;
    std::uint64_t next_ns;
    std::function<void()> callback;
  };

  eprosima::fastdds::dds::DataWriter* create_writer(
      const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
      eprosima::fastdds::dds::DataWriterListener* listener);
  void create_reader(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
                     SubscriptionBase* subscription);
  eprosima::fastdds::dds::Topic* find_or_create_topic(const std::string& topic,
                                                      eprosima::fastdds::dds::TopicDataType* type);
  void wake();
  void process_inputs();
  void publish_health(bool force);
  void signal_loop();

  NodeOptions options_;
  std::uint64_t start_ns_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<std::shared_ptr<void>> owned_;
  std::vector<std::unique_ptr<SubscriptionBase>> subscriptions_;
  std::vector<InputStatus> last_inputs_;
  std::vector<bool> required_;  // per subscription: counts for the health state
  std::vector<Timer> timers_;

  struct HealthWriter;
  std::unique_ptr<HealthWriter> health_;
  HealthState component_state_ = HealthState::kOk;
  std::string component_reason_;
  std::uint64_t drops_ = 0;
  std::function<void(const InputStatus&)> on_input_change_;

  std::mutex mutex_;
  std::condition_variable wakeup_;
  bool woken_ = false;
  std::atomic<bool> stop_{false};
  std::thread signal_thread_;
};

}  // namespace aras::runtime
