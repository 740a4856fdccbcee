#include "aras/runtime/node.hpp"

#include <pthread.h>
#include <systemd/sd-daemon.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <type_traits>
#include <utility>

#include "aras/msg/healthPubSubTypes.h"
#include "aras/runtime/log.hpp"
#include "node_private.hpp"

namespace aras::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {

constexpr std::int64_t kInputCheckPeriodNs = 20'000'000;  // start-up timeouts are timed by this

aras::msg::HealthState to_idl(HealthState state) {
  switch (state) {
    case HealthState::kStarting:
      return aras::msg::HEALTH_STATE_STARTING;
    case HealthState::kOk:
      return aras::msg::HEALTH_STATE_OK;
    case HealthState::kDegraded:
      return aras::msg::HEALTH_STATE_DEGRADED;
    case HealthState::kFault:
      return aras::msg::HEALTH_STATE_FAULT;
  }
  return aras::msg::HEALTH_STATE_FAULT;
}

sigset_t termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// Simulated time changes what the XML profiles say in code, the same for every topic: a
// reader's DDS deadline would fire on the wall clock (the node's monitors judge ages on its own
// clock instead), and lockstep delivery must lose nothing, so it is reliable with room for a
// step. Outside lockstep a writer keeps offering its profile's deadline: a reader on the wall
// clock (a recorder beside a simulator paced in real time) requests it, and an offer without it
// is incompatible, whereas an offer missed in simulated time is only counted. In lockstep every
// reader is on simulated time too, and a loaded run misses its deadlines all the time (two
// lockstep chains beside a busy core failed with writers offering them, unexplained).
template <class Qos>
void adapt_to_clock(Qos& qos, bool simulated, bool lockstep) {
  if (!simulated) return;
  if (std::is_same_v<Qos, dds::DataReaderQos> || lockstep) {
    qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  }
  if (!lockstep) return;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kDeepHistoryDepth;
}

// Tells InstanceOwners which partitions each writer of a keyed topic publishes in, and the node
// when a participant last authenticated (DDS-Security).
class DiscoveryListener final : public dds::DomainParticipantListener {
 public:
  DiscoveryListener(InstanceOwners& owners, std::atomic<std::uint64_t>& last_authorized_ns)
      : owners_(owners), last_authorized_ns_(last_authorized_ns) {}

  void onParticipantAuthentication(
      dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status ==
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      last_authorized_ns_.store(monotonic_ns());
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    const TopicInfo* topic = find_bus_topic(info.info.topicName().to_string());
    if (topic == nullptr || topic->key.empty()) return;
    const std::string id = writer_id(info.info.guid());
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    if (info.status == Status::DISCOVERED_WRITER || info.status == Status::CHANGED_QOS_WRITER) {
      owners_.announced(id, info.info.m_qos.m_partition.names());
    } else {
      owners_.gone(id, monotonic_ns());
    }
  }

 private:
  InstanceOwners& owners_;
  std::atomic<std::uint64_t>& last_authorized_ns_;
};

// How long after a participant authenticated a secured node makes again the readers no writer
// matches (Node::repair_secure_pairings) [ns].
constexpr std::uint64_t kRepairPairingsAfterNs = 3'000'000'000;

}  // namespace

Node::Node(NodeOptions options) : Node(std::move(options), std::nullopt) {}

Node::Node(NodeOptions options, const ClockOwnerOptions& owner)
    : Node(std::move(options), [&] {
        if (!(owner.step > 0.0) || owner.duration < 0.0 || owner.real_time_factor < 0.0) {
          throw NodeError("clock owner: step must be > 0 s, duration and real-time factor >= 0");
        }
        return std::optional<ClockOwnerOptions>(owner);
      }()) {}

Node::Node(NodeOptions options, std::optional<ClockOwnerOptions> owner)
    : options_(std::move(options)),
      clock_(owner ? ClockMode::kOwner : options_.clock),
      owners_(!options_.dds_security.empty()),
      discovery_(std::make_unique<DiscoveryListener>(owners_, last_authorized_ns_)),
      owner_(std::move(owner)) {
  // Block the termination signals before Fast DDS starts its threads, so that they inherit the
  // mask and only signal_loop() sees SIGINT/SIGTERM.
  const sigset_t signals = termination_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  participant_ = create_participant(options_, discovery_.get());
  try {
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      throw NodeError("cannot create DDS publisher/subscriber for " + options_.component);
    }

    health_ = std::make_unique<HealthWriter>();
    auto listener = std::make_unique<WriterListener>();
    const std::string health_topic(bus::kHealth.name());
    auto* writer = create_writer(health_topic, new aras::msg::HealthPubSubType(), listener.get(),
                                 options_.component);
    health_->publisher = std::make_unique<Publisher<aras::msg::HealthPubSubType>>(
        writer, std::move(listener), options_.component, health_topic, clock_, options_.component);
    health_->sample.component_name(options_.component);
    health_->sample.clock(to_string(clock_.mode()));

    if (clock_.simulated()) sim_ = std::make_unique<SimulatedTime>(*this);
  } catch (...) {
    // The participant's threads would call listeners about to be destroyed with this node.
    delete_participant(participant_);
    throw;
  }
  signal_thread_ = std::thread([this] { signal_loop(); });
}

Node::~Node() {
  request_stop();
  if (worker_.joinable()) {
    job_wakeup_.notify_all();
    worker_.join();
  }
  if (signal_thread_.joinable()) {
    pthread_kill(signal_thread_.native_handle(), SIGTERM);
    signal_thread_.join();
  }
  delete_participant(participant_);
}

void Node::signal_loop() {
  const sigset_t signals = termination_signals();
  int signal = 0;
  sigwait(&signals, &signal);
  request_stop();
}

dds::Topic* Node::find_or_create_topic(const std::string& topic, dds::TopicDataType* type) {
  dds::TypeSupport support(type);
  without_type_objects(support);
  const dds::TypeSupport registered = participant_->find_type(support.get_type_name());
  if (registered.empty()) {
    support.register_type(participant_);
  } else if ((dynamic_cast<SerializedPubSubType*>(registered.get()) == nullptr) !=
             (dynamic_cast<SerializedPubSubType*>(support.get()) == nullptr)) {
    // A participant has one type per name: its samples are either typed or serialized.
    throw NodeError(topic + ": " + support.get_type_name() +
                    " is used both typed and serialized in one node");
  }
  if (auto* existing = dynamic_cast<dds::Topic*>(participant_->lookup_topicdescription(topic))) {
    return existing;
  }
  auto* created =
      participant_->create_topic(topic, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw NodeError("cannot create DDS topic " + topic);
  return created;
}

// Why Fast DDS refused an endpoint its profile describes: under DDS-Security, most likely the
// identity's grant; else the profile's QoS.
std::string Node::refused(const std::string& kind, const std::string& topic) const {
  if (!options_.dds_security.empty()) {
    return "cannot create a " + kind + " of " + topic + ": DDS-Security (" + options_.dds_security +
           ") does not grant it to '" + security_identity(options_) + "', or its profile in " +
           options_.dds_topic_profiles_file + " is unusable";
  }
  return options_.dds_topic_profiles_file + ": no usable data_" + kind + " profile '" + topic + "'";
}

dds::DataWriter* Node::create_writer(const std::string& topic, dds::TopicDataType* type,
                                     dds::DataWriterListener* listener,
                                     const std::string& instance) {
  dds::Topic* dds_topic = find_or_create_topic(topic, type);
  dds::Publisher* publisher = publisher_;
  if (!instance.empty()) {
    dds::Publisher*& own = instance_publishers_[instance];
    if (own == nullptr) {
      dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
      qos.partition().push_back("");  // readers that know no partitions still match
      qos.partition().push_back(instance.c_str());
      own = participant_->create_publisher(qos);
      if (own == nullptr) throw NodeError("cannot create a DDS publisher in partition " + instance);
    }
    publisher = own;
  }
  dds::DataWriterQos qos;
  if (publisher->get_datawriter_qos_from_profile(topic, qos) != ReturnCode_t::RETCODE_OK) {
    throw NodeError(options_.dds_topic_profiles_file + ": no data_writer profile '" + topic + "'");
  }
  adapt_to_clock(qos, clock_.simulated(), lockstep());
  dds::DataWriter* writer = publisher->create_datawriter(dds_topic, qos, listener);
  if (writer == nullptr) throw NodeError(refused("writer", topic));
  return writer;
}

void Node::create_reader(const std::string& topic, dds::TopicDataType* type,
                         SubscriptionBase* subscription, bool every_sample) {
  const bool keyed = type->m_isGetKeyDefined;  // `type` may be gone once registered
  dds::Topic* dds_topic = find_or_create_topic(topic, type);
  dds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(topic, qos) != ReturnCode_t::RETCODE_OK) {
    throw NodeError(options_.dds_topic_profiles_file + ": no data_reader profile '" + topic + "'");
  }
  adapt_to_clock(qos, clock_.simulated(), lockstep());
  if (every_sample) keep_every_sample(qos);
  if (keyed) make_room_for_instances(qos);
  dds::DataReader* reader = subscriber_->create_datareader(dds_topic, qos, subscription);
  if (reader == nullptr) throw NodeError(refused("reader", topic));
  subscription->attach(reader, dds_topic, qos);
  if (keyed) subscription->check_owners(&owners_);
}

double Node::judged_deadline(const TopicInfo& topic) const {
  return clock_.simulated() || !topic.key.empty() ? topic.deadline : 0.0;
}

double Node::liveness_window(const TopicInfo& topic) {
  const double period = topic.rate_hz > 0.0 ? 1.0 / topic.rate_hz : 1.0;
  return std::max(topic.deadline, 2.5 * period);
}

bool Node::lockstep() const {
  return clock_.mode() == ClockMode::kLockstep || (owner_ && owner_->lockstep);
}

void Node::every(double period, std::function<void()> callback, Tick tick) {
  const auto period_ns = s_to_ns(period);
  if (period_ns <= 0) throw NodeError("every(): period must be > 0 s");
  // Simulated timers start on their grid at the first step (run_step()).
  const std::uint64_t first =
      clock_.simulated() ? 0 : monotonic_ns() + static_cast<std::uint64_t>(period_ns);
  timers_.push_back({period_ns, first, std::move(callback), tick});
}

void Node::set_health(HealthState state, const std::string& reason) {
  component_state_ = state;
  component_reason_ = reason;
  publish_health(false);
}

void Node::wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  wakeup_.notify_one();
}

void Node::wait_until(std::uint64_t until_ns) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t now = monotonic_ns();
  if (!woken_ && until_ns > now && !stop_.load()) {
    wakeup_.wait_for(lock, std::chrono::nanoseconds(until_ns - now), [this] { return woken_; });
  }
  woken_ = false;
}

void Node::request_stop() {
  stop_.store(true);
  wake();
  job_wakeup_.notify_all();
}

void Node::post(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    posted_.push_back(std::move(task));
    woken_ = true;
  }
  wakeup_.notify_one();
}

void Node::run_posted() {
  std::vector<std::function<void()>> tasks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks.swap(posted_);
  }
  for (auto& task : tasks) task();
}

bool Node::start_job(std::function<void()> job, std::function<void()> done) {
  if (job_running_.exchange(true)) return false;
  {
    std::lock_guard<std::mutex> lock(job_mutex_);
    job_ = std::move(job);
    job_done_ = std::move(done);
  }
  if (!worker_.joinable()) worker_ = std::thread([this] { worker_loop(); });
  job_wakeup_.notify_one();
  return true;
}

void Node::worker_loop() {
  // The worker inherits the blocked termination signals from the constructor's thread.
  while (true) {
    std::function<void()> job;
    std::function<void()> done;
    {
      std::unique_lock<std::mutex> lock(job_mutex_);
      job_wakeup_.wait(lock, [this] { return job_ || stop_.load(); });
      if (stop_.load()) return;
      job.swap(job_);
      done.swap(job_done_);
    }
    // A job's exception is the loop's: rethrown there, it ends spin() as any callback's would.
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    post([this, done = std::move(done), error] {
      job_running_.store(false);
      if (error) std::rethrow_exception(error);
      if (done) done();
    });
  }
}

void Node::take_inputs() {
  if (!options_.dds_security.empty()) repair_secure_pairings();
  for (auto& subscription : subscriptions_) subscription->process();
  for (auto& mirror : mirrors_) mirror.reader->process();
}

// A guard against the races in Fast DDS 2.9's crypto-token exchange that upstream fixed later
// (README.md, "DDS-Security"): endpoint tokens are sent once, so a lost one leaves a reader
// unmatched with a participant that has just authenticated, for good. A reader made again has
// fresh tokens exchanged for it. So a while after a participant authenticated, each reader no
// writer matches is made again, once per authentication: one that has no writer to hear costs a
// reader's discovery, nothing more.
void Node::repair_secure_pairings() {
  const std::uint64_t authorized = last_authorized_ns_.load();
  if (authorized == 0 || authorized == repaired_after_ns_ ||
      monotonic_ns() < authorized + kRepairPairingsAfterNs)
    return;
  repaired_after_ns_ = authorized;
  const auto make_again = [this](SubscriptionBase& input) {
    if (input.matched_writers() > 0) return;
    subscriber_->delete_datareader(input.reader());
    auto* reader = subscriber_->create_datareader(input.dds_topic(), input.reader_qos(), &input);
    if (reader == nullptr) throw NodeError(refused("reader", input.topic()));
    input.attach(reader, input.dds_topic(), input.reader_qos());
    log(LogLevel::kInfo, input.topic() +
                             ": no writer matched since a participant authenticated: reader made "
                             "again (DDS-Security pairing)");
  };
  for (auto& subscription : subscriptions_) make_again(*subscription);
  for (auto& mirror : mirrors_) make_again(*mirror.reader);
}

void Node::assess_inputs() {
  const std::uint64_t now = clock_.now_ns();
  last_inputs_.resize(subscriptions_.size());
  bool changed = false;
  for (std::size_t i = 0; i < subscriptions_.size(); ++i) {
    InputStatus status = subscriptions_[i]->monitor().status(now);
    status.silent_instances = subscriptions_[i]->silent_instances();
    InputStatus& last = last_inputs_[i];
    if (required_[i] && status.stale && !last.stale) input_lost_ = true;
    const bool differs = status.stale != last.stale || status.reason != last.reason ||
                         status.received != last.received || status.writers != last.writers ||
                         status.silent_instances != last.silent_instances;
    last = std::move(status);
    if (differs) {
      changed = true;
      if (on_input_change_) on_input_change_(last);
    }
  }
  std::string conflict;
  for (const auto& mirror : mirrors_) {
    for (const auto& instance : mirror.reader->instances()) {
      if (instance.writers < 2 || !mirror.publisher->instances().count(instance.instance)) continue;
      conflict = mirror.publisher->topic() + ": another live writer publishes " +
                 (instance.instance.empty() ? std::string("it") : instance.instance) + " too";
    }
  }
  if (conflict != writer_conflict_) {
    writer_conflict_ = conflict;
    changed = true;
  }
  if (changed) publish_health(false);
}

void Node::set_metric(const std::string& name, double value) {
  for (auto& [known, v] : metrics_) {
    if (known == name) {
      v = value;
      return;
    }
  }
  metrics_.emplace_back(name, value);
}

void Node::run_timers() {
  const std::uint64_t now = clock_.now_ns();
  const bool input_lost = std::exchange(input_lost_, false) && !clock_.simulated();
  for (auto& timer : timers_) {
    if (input_lost && timer.tick == Tick::kAlsoWhenAnInputIsLost && now < timer.next_ns) {
      timer.callback();
      if (stop_.load()) return;
      continue;
    }
    if (now < timer.next_ns) continue;
    // Keep the phase; after an overrun skip the missed ticks instead of bursting.
    timer.next_ns += static_cast<std::uint64_t>(timer.period_ns);
    if (timer.next_ns <= now) timer.next_ns = now + static_cast<std::uint64_t>(timer.period_ns);
    timer.callback();
    if (stop_.load()) return;
  }
}

void Node::publish_health(bool force) {
  std::vector<InputStatus> required;
  for (std::size_t i = 0; i < last_inputs_.size(); ++i) {
    if (required_[i]) required.push_back(last_inputs_[i]);
  }
  HealthReport report = writer_conflict_.empty()
                            ? assess_health(component_state_, component_reason_, required)
                            : HealthReport{HealthState::kFault, writer_conflict_};
  const bool changed = report.state != health_->last.state || report.reason != health_->last.reason;
  if (!force && !changed) return;
  auto& sample = health_->sample;
  sample.state(to_idl(report.state));
  sample.reason(report.reason);
  std::uint64_t drops = drops_;
  for (const auto& subscription : subscriptions_) drops += subscription->refused();
  for (const auto& mirror : mirrors_) drops += mirror.reader->refused();
  sample.drops(drops);
  sample.realtime_ns(realtime_ns());
  sample.metrics().resize(metrics_.size());
  for (std::size_t i = 0; i < metrics_.size(); ++i) {
    sample.metrics()[i].name(metrics_[i].first);
    sample.metrics()[i].value(metrics_[i].second);
  }
  sample.inputs().resize(last_inputs_.size());
  for (std::size_t i = 0; i < last_inputs_.size(); ++i) {
    const InputStatus& in = last_inputs_[i];
    auto& out = sample.inputs()[i];
    out.topic(in.topic);
    out.received(in.received);
    out.stale(in.stale);
    out.age(in.age);
    out.samples(in.samples);
    out.deadline_misses(in.deadline_misses);
    out.writers(in.writers);
    out.silent_instances(in.silent_instances);
  }
  health_->publisher->publish(sample);
  health_->last = std::move(report);
}

int Node::spin() {
  sd_notify(0, "READY=1");
  int code = 0;
  switch (clock_.mode()) {
    case ClockMode::kWall:
      code = spin_wall();
      break;
    case ClockMode::kSim:
    case ClockMode::kLockstep:
      code = spin_follower();
      break;
    case ClockMode::kOwner:
      code = spin_owner();
      break;
  }
  sd_notify(0, "STOPPING=1");
  return code;
}

int Node::spin_wall() {
  const std::int64_t health_period_ns = s_to_ns(options_.health_period);
  Watchdog watchdog;
  while (!stop_.load()) {
    const std::uint64_t next_input_check = monotonic_ns() + kInputCheckPeriodNs;
    run_posted();
    take_inputs();
    assess_inputs();
    run_timers();
    const std::uint64_t now = monotonic_ns();
    if (now >= next_health_ns_) {
      publish_health(true);
      next_health_ns_ = now + static_cast<std::uint64_t>(health_period_ns);
    }
    std::uint64_t until = std::min({next_input_check, next_health_ns_, watchdog.kick()});
    for (const auto& timer : timers_) until = std::min(until, timer.next_ns);
    wait_until(until);
  }
  return 0;
}

}  // namespace aras::runtime
