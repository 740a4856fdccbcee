// The process side every ARAS node shares: a DDS participant and QoS from the XML profiles in
// config/dds/, typed publishers and subscriptions whose QoS profile is named after the topic,
// input freshness (deadline, start-up timeout, writer loss), health on aras/health, timers, clean
// shutdown on SIGINT/SIGTERM and systemd notification. A node's main() builds one Node, adds its
// publishers, subscriptions and timers, then calls spin(). Every callback runs on the thread that
// calls spin(), so component code needs no locking.
//
// Time is the node's Clock (NodeOptions::clock): wall, or simulated from aras/clock, or
// simulated in lockstep with the clock's owner. Component code reads now() and never a system
// clock, so the same node runs on the vehicle, in the ride simulator and in replay.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "aras/runtime/bus.hpp"
#include "aras/runtime/clock.hpp"
#include "aras/runtime/config.hpp"
#include "aras/runtime/endpoints.hpp"
#include "aras/runtime/health.hpp"
#include "aras/runtime/instance_owners.hpp"
#include "aras/runtime/lockstep.hpp"
#include "aras/runtime/participant.hpp"
#include "aras/runtime/serialized.hpp"

namespace aras::runtime {

// How a node that owns the simulated clock runs it (the ride simulator, the replayer,
// aras-clock): the second Node constructor.
struct ClockOwnerOptions {
  double step = 0.01;     // simulated time per step [s], > 0
  double duration = 0.0;  // simulated time to run, then spin() returns; 0 = until stopped [s]
  double real_time_factor = 0.0;  // simulated over wall time, 0 = as fast as possible [-]
  bool lockstep = true;           // wait for every participant's ack of each step [-]
  // Lockstep: the participants (component names) the run waits for before its first step; any
  // other node that joins before then takes part too [-].
  std::vector<std::string> participants;
};

class Node {
 public:
  explicit Node(NodeOptions options);
  // A node that owns the simulated clock: spin() runs it, and the node's own timers run on it
  // as a participant's would (options.clock is ignored).
  Node(NodeOptions options, const ClockOwnerOptions& owner);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // A writer of `topic` (aras::bus::kImu ...), with the QoS profile named after it. Beside it
  // the node reads its own topic, to notice another live writer of an instance it publishes
  // (reported as FAULT in aras/health).
  // A keyed topic's writer owns one instance: see the overload below.
  template <class PubSubType>
  Publisher<PubSubType>& advertise(const Topic<PubSubType>& topic) {
    if (!topic.info->key.empty()) {
      throw NodeError(std::string(topic.name()) +
                      " is keyed: its writer owns one instance, advertise(topic, key)");
    }
    return advertise_instance(topic, {});
  }
  // A writer of the one instance of keyed `topic` that `key`'s @key member names
  // (instance_owners.hpp): readers take its samples of that instance only, and it sends no other.
  template <class PubSubType>
  Publisher<PubSubType>& advertise(const Topic<PubSubType>& topic,
                                   const typename PubSubType::type& key) {
    return advertise_instance(topic, bus::instance_of(key));
  }

  // Whether a stale input degrades the node: optional inputs (a gateway forwarding HMI commands
  // that may have no producer) are reported in aras/health but do not change its state.
  enum class InputRole { kRequired, kOptional };

  // A reader of `topic` with the QoS profile named after it; the callback (may be empty) runs on
  // the spin() thread for every valid sample. The handle returned is the component's view of the
  // input: latest(), age(), why_stale(), instances().
  template <class PubSubType>
  Input<PubSubType>& subscribe(const Topic<PubSubType>& topic,
                               typename Subscription<PubSubType>::Callback on_sample,
                               InputRole role = InputRole::kRequired) {
    const std::string name(topic.name());
    auto subscription = std::make_unique<Subscription<PubSubType>>(
        name, clock_, options_.startup_timeout, judged_deadline(*topic.info),
        liveness_window(*topic.info), clock_.simulated(), [this] { wake(); }, std::move(on_sample));
    auto& ref = *subscription;
    create_reader(name, new PubSubType(), subscription.get());
    subscriptions_.push_back(std::move(subscription));
    required_.push_back(role == InputRole::kRequired);
    return ref;
  }

  // An input the component only reads through its handle.
  template <class PubSubType>
  Input<PubSubType>& input(const Topic<PubSubType>& topic, InputRole role = InputRole::kRequired) {
    return subscribe(topic, nullptr, role);
  }

  // Untyped endpoints for the recorder and the replayer: a bus topic by name, samples as their
  // serialized payload (see serialized.hpp). NodeError when `topic` is not on the bus. The
  // readers keep 64 samples (per instance) until taken: a late loop loses none of them.
  SerializedPublisher& advertise_serialized(std::string_view topic);
  SerializedSubscription& subscribe_serialized(std::string_view topic,
                                               SerializedSubscription::Callback on_sample,
                                               InputRole role = InputRole::kOptional);

  // When else a periodic callback runs. kAlsoWhenAnInputIsLost: on the wall clock also at once
  // when a required input goes stale (deadline missed, writer lost), so that a function says
  // UNAVAILABLE within the input's deadline or lease rather than up to a period later; the
  // period's phase is kept. In simulated time only on the period's grid, as every step is.
  enum class Tick { kPeriodic, kAlsoWhenAnInputIsLost };

  // Runs `callback` every `period` seconds of the node's clock on the spin() thread, first after
  // one period (simulated: on the period's grid from 0).
  void every(double period, std::function<void()> callback, Tick tick = Tick::kPeriodic);

  // From any thread: runs `task` on the spin() thread at its next turn (before its timers).
  void post(std::function<void()> task);

  // Long work off the loop (a solve): runs `job` on the node's worker thread while the loop keeps
  // serving inputs, timers, health and the watchdog, then `done` on the spin() thread. One job
  // at a time: false (nothing started) while one runs. In lockstep a step is acknowledged only
  // once the jobs it started are done, so that their results belong to it.
  bool start_job(std::function<void()> job, std::function<void()> done);
  bool job_running() const { return job_running_.load(); }

  // The component's own verdict, merged with input freshness into aras/health.
  void set_health(HealthState state, const std::string& reason);
  // One of the component's own figures, carried in aras/health's metrics with its latest value.
  void set_metric(const std::string& name, double value);
  // An input sample or frame rejected as bad; reported in aras/health.
  void count_drop() { ++drops_; }
  // Lockstep over a channel outside DDS (the CAN bus between the ride simulator and the
  // gateway): `sent` counts this node's messages on `channel` so far, reported with its writers'
  // marks at every step ...
  void lockstep_sent(const std::string& channel, std::function<std::uint64_t()> sent);
  // ... and `received` those it has received from the others: a step runs only once every
  // message they sent before it has arrived. It is polled while a step waits, so it may take
  // what is waiting; another thread's notify_input() wakes the loop to poll at once.
  void lockstep_received(const std::string& channel, std::function<std::uint64_t()> received);
  // From any thread: an input outside DDS arrived.
  void notify_input() { wake(); }
  // Called on the spin() thread whenever an input's freshness or reason changes.
  void on_input_change(std::function<void(const InputStatus&)> callback) {
    on_input_change_ = std::move(callback);
  }

  // Notifies systemd (READY=1, then WATCHDOG=1 if WATCHDOG_USEC is set) and runs until SIGINT,
  // SIGTERM or request_stop() (a clock owner: or the end of its duration). Returns the process
  // exit code. A lockstep owner whose participant stops acknowledging throws NodeError naming it.
  int spin();
  void request_stop();

  // The node's time [ns] / [s]: stamps, ages and timers are on it.
  std::uint64_t now_ns() const { return clock_.now_ns(); }
  double now() const { return clock_.now(); }
  const Clock& clock() const { return clock_; }

  const NodeOptions& options() const { return options_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  struct Timer {
    std::int64_t period_ns;
    std::uint64_t next_ns;
    std::function<void()> callback;
    Tick tick;
  };
  struct HealthWriter;
  struct SimulatedTime;
  struct Channel {
    std::string name;
    std::function<std::uint64_t()> count;
  };
  // A writer and the reader of its own topic that watches for other writers of its instances.
  struct Mirror {
    PublisherBase* publisher;
    std::unique_ptr<SubscriptionBase> reader;
  };

  template <class PubSubType>
  Publisher<PubSubType>& advertise_instance(const Topic<PubSubType>& topic,
                                            const std::string& instance) {
    const std::string name(topic.name());
    auto listener = std::make_unique<WriterListener>();
    auto* writer = create_writer(name, new PubSubType(), listener.get(), instance);
    auto publisher = std::make_unique<Publisher<PubSubType>>(
        writer, std::move(listener), options_.component, name, clock_, instance);
    auto& ref = *publisher;
    auto mirror = std::make_unique<Subscription<PubSubType>>(
        name, clock_, 0.0, 0.0, liveness_window(*topic.info), false, [this] { wake(); }, nullptr);
    create_reader(name, new PubSubType(), mirror.get());
    mirrors_.push_back({publisher.get(), std::move(mirror)});
    publishers_.push_back(std::move(publisher));
    return ref;
  }

  // How recently a writer must have published an instance to count as live: 2.5 periods of the
  // topic, or its deadline if longer [s].
  static double liveness_window(const TopicInfo& topic);
  // The deadline an input's monitor judges its age against on the node's clock, or 0 when DDS
  // deadline events decide (wall time, unkeyed topics). DDS deadlines are per instance: on a
  // keyed topic one silent instance (a function gone) would flag the whole topic stale every
  // period while the others keep arriving, so its freshness is the age of the newest sample of
  // any instance, and silent instances are named on their own (silent_instances).
  double judged_deadline(const TopicInfo& topic) const;

  // `instance`: the one a keyed topic's writer owns, its DDS partition; empty: the default
  // partition alone.
  eprosima::fastdds::dds::DataWriter* create_writer(
      const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
      eprosima::fastdds::dds::DataWriterListener* listener, const std::string& instance = {});
  // `every_sample`: a deep history, so that a busy loop takes late what it would otherwise lose
  // (the recorder's readers).
  void create_reader(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
                     SubscriptionBase* subscription, bool every_sample = false);
  eprosima::fastdds::dds::Topic* find_or_create_topic(const std::string& topic,
                                                      eprosima::fastdds::dds::TopicDataType* type);
  void wake();
  std::string refused(const std::string& kind, const std::string& topic) const;
  // Waits on the wall clock until woken, `until_ns` (monotonic) or stop.
  void wait_until(std::uint64_t until_ns);
  void take_inputs();
  void repair_secure_pairings();
  void run_posted();
  void worker_loop();
  void assess_inputs();
  void run_timers();
  void publish_health(bool force);
  void signal_loop();

  int spin_wall();
  int spin_follower();
  int spin_owner();
  // Simulated time: the step at `time_ns` with the given marks (lockstep) or none.
  void run_step(std::uint64_t time_ns, const StepMarks* marks);
  // Lockstep: whether every input listed in `marks` arrived; else `waiting` names one.
  bool inputs_arrived(const StepMarks& marks, std::string& waiting) const;
  // Lockstep: this node's writers and their last sequence numbers.
  std::vector<WriterMark> own_marks() const;
  // Whether this node delivers in lockstep (participant, or owner of a lockstep run).
  bool lockstep() const;

  Node(NodeOptions options, std::optional<ClockOwnerOptions> owner);

  NodeOptions options_;
  Clock clock_;
  InstanceOwners owners_;
  // When a participant last authenticated, and the authentication repair_secure_pairings() last
  // answered [ns, monotonic; 0 none].
  std::atomic<std::uint64_t> last_authorized_ns_{0};
  std::uint64_t repaired_after_ns_ = 0;
  // Feeds owners_ and last_authorized_ns_ from discovery; outlives the participant.
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipantListener> discovery_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  // Per owned instance: a publisher in its partition and the default one.
  std::map<std::string, eprosima::fastdds::dds::Publisher*> instance_publishers_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<std::unique_ptr<PublisherBase>> publishers_;
  std::vector<std::unique_ptr<SubscriptionBase>> subscriptions_;
  std::vector<Mirror> mirrors_;
  std::string writer_conflict_;  // another writer of an instance this node publishes
  std::vector<InputStatus> last_inputs_;
  std::vector<bool> required_;  // per subscription: counts for the health state
  std::vector<Timer> timers_;
  bool input_lost_ = false;  // a required input went stale since the last run_timers() [-]
  std::uint64_t next_health_ns_ = 0;
  std::vector<Channel> sent_channels_, received_channels_;  // lockstep outside DDS

  std::optional<ClockOwnerOptions> owner_;
  std::unique_ptr<HealthWriter> health_;
  std::unique_ptr<SimulatedTime> sim_;
  HealthState component_state_ = HealthState::kOk;
  std::string component_reason_;
  std::vector<std::pair<std::string, double>> metrics_;
  std::uint64_t drops_ = 0;
  std::function<void(const InputStatus&)> on_input_change_;

  std::mutex mutex_;
  std::condition_variable wakeup_;
  bool woken_ = false;
  std::atomic<bool> stop_{false};
  std::thread signal_thread_;
  std::vector<std::function<void()>> posted_;  // guarded by mutex_

  std::mutex job_mutex_;
  std::condition_variable job_wakeup_;
  std::function<void()> job_;       // guarded by job_mutex_
  std::function<void()> job_done_;  // guarded by job_mutex_
  std::atomic<bool> job_running_{false};
  std::thread worker_;
};

}  // namespace aras::runtime
