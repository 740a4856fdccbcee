#include "aras/runtime/node.hpp"

#include <pthread.h>
#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "aras/msg/healthPubSubTypes.h"
#include "aras/msg/register_all_types.hpp"
#include "aras/runtime/paths.hpp"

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

}  // namespace

void without_type_objects(dds::TypeSupport& support) {
  // Fast DDS 2.9.1 builds the complete type of every remote endpoint whose discovery data
  // carries a TypeObject, and crashes (issue #3296) on a sequence of a struct it has not
  // registered (Health's sequence<InputStatus>): any other supplier's process on the domain that
  // has not registered our types would die on discovering us. Endpoints then match by type name
  // alone; our own tools take the types from the IDL (register_all_types).
  support->auto_fill_type_object(false);
  support->auto_fill_type_information(false);
}

namespace {

bool file_exists(const std::string& path) { return access(path.c_str(), R_OK) == 0; }

}  // namespace

std::string default_dds_profiles_file() { return config_dir() + "/dds/aras_profiles.xml"; }

std::string default_dds_topic_profiles_file() {
  return generated_config_dir() + "/dds/aras_topics.xml";
}

NodeOptions load_node_options(const ConfigNode& config, const std::string& component) {
  NodeOptions options;
  options.component = component;
  options.dds_profiles_file = default_dds_profiles_file();
  options.dds_topic_profiles_file = default_dds_topic_profiles_file();
  if (config.has("node")) {
    const ConfigNode node = config.child("node");
    options.dds_profiles_file = node.text_or("dds_profiles", options.dds_profiles_file);
    options.dds_topic_profiles_file =
        node.text_or("dds_topic_profiles", options.dds_topic_profiles_file);
    options.participant_profiles_file =
        node.text_or("dds_participant_profiles", options.participant_profiles_file);
    options.participant_profile =
        node.text_or("dds_participant_profile", options.participant_profile);
    options.domain_id = static_cast<std::uint32_t>(node.integer_or("domain_id", 0, 0, 232));
    options.health_period = node.number_or("health_period", options.health_period, 0.05, 60.0);
    options.startup_timeout =
        node.number_or("startup_timeout", options.startup_timeout, 0.01, 600.0);
  }
  if (const char* file = std::getenv("ARAS_DDS_PROFILES"); file && *file) {
    options.dds_profiles_file = file;
  }
  if (const char* file = std::getenv("ARAS_DDS_TOPIC_PROFILES"); file && *file) {
    options.dds_topic_profiles_file = file;
  }
  if (const char* file = std::getenv("ARAS_DDS_PARTICIPANT_PROFILES"); file && *file) {
    options.participant_profiles_file = file;
  }
  if (const char* name = std::getenv("ARAS_DDS_PARTICIPANT_PROFILE"); name && *name) {
    options.participant_profile = name;
  }
  if (const char* domain = std::getenv("ARAS_DOMAIN_ID"); domain && *domain) {
    char* end = nullptr;
    const long value = std::strtol(domain, &end, 10);
    if (*end != '\0' || value < 0 || value > 232) {
      throw ConfigError(std::string("ARAS_DOMAIN_ID: '") + domain + "' is not a domain id 0..232");
    }
    options.domain_id = static_cast<std::uint32_t>(value);
  }
  return options;
}

dds::DomainParticipant* create_participant(const NodeOptions& options,
                                           dds::DomainParticipantListener* listener) {
  // Writers announce their types' TypeObjects, and Fast DDS 2.9's discovery threads resolve them
  // in the process-wide TypeObjectFactory, where the generated types otherwise register lazily,
  // concurrently, and sometimes not at all: a remote sequence type it has not seen crashes it.
  // Registering every bus type before the participant exists closes both holes.
  aras::msg::register_all_types();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const auto load = [factory](const std::string& file) {
    if (!file_exists(file) || factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw NodeError(file + ": cannot load Fast DDS XML profiles");
    }
  };
  load(options.dds_topic_profiles_file);
  load(options.dds_profiles_file);
  if (!options.participant_profiles_file.empty()) load(options.participant_profiles_file);
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw NodeError(options.dds_profiles_file + ": no participant profile '" +
                    options.participant_profile + "'");
  }
  qos.name("aras/" + options.component);
  auto* participant = factory->create_participant(options.domain_id, qos, listener);
  if (participant == nullptr) {
    throw NodeError("cannot create DDS participant on domain " + std::to_string(options.domain_id) +
                    " with profile '" + options.participant_profile + "' of " +
                    options.dds_profiles_file);
  }
  return participant;
}

// ---------------------------------------------------------------------------------------------
// SubscriptionBase: DDS listener threads record, the node thread applies.

SubscriptionBase::SubscriptionBase(std::string topic, std::uint64_t start_ns,
                                   double startup_timeout, std::function<void()> wake)
    : monitor_(std::move(topic), start_ns, startup_timeout), wake_(std::move(wake)) {}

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
  const std::uint64_t now = monotonic_ns();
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
  if (data_.exchange(false)) take_samples(now);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Health writer.

struct Node::HealthWriter {
  std::unique_ptr<Publisher<aras::msg::HealthPubSubType>> publisher;
  aras::msg::Health sample;
  HealthReport last;
  std::uint64_t last_publish_ns = 0;
};

// ---------------------------------------------------------------------------------------------
// Node.

namespace {

sigset_t termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

Node::Node(NodeOptions options) : options_(std::move(options)), start_ns_(monotonic_ns()) {
  // Block the termination signals before Fast DDS starts its threads, so that they inherit the
  // mask and only signal_loop() sees SIGINT/SIGTERM.
  const sigset_t signals = termination_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  participant_ = create_participant(options_);
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw NodeError("cannot create DDS publisher/subscriber for " + options_.component);
  }

  health_ = std::make_unique<HealthWriter>();
  auto listener = std::make_unique<WriterListener>();
  auto* writer = create_writer(std::string(bus::kHealth.name()), new aras::msg::HealthPubSubType(),
                               listener.get());
  health_->publisher = std::make_unique<Publisher<aras::msg::HealthPubSubType>>(
      writer, std::move(listener), options_.component);
  health_->sample.component_name(options_.component);

  signal_thread_ = std::thread([this] { signal_loop(); });
}

Node::~Node() {
  request_stop();
  if (signal_thread_.joinable()) {
    pthread_kill(signal_thread_.native_handle(), SIGTERM);
    signal_thread_.join();
  }
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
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
  if (participant_->find_type(support.get_type_name()).empty()) {
    support.register_type(participant_);
  }
  if (auto* existing = dynamic_cast<dds::Topic*>(participant_->lookup_topicdescription(topic))) {
    return existing;
  }
  auto* created =
      participant_->create_topic(topic, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw NodeError("cannot create DDS topic " + topic);
  return created;
}

dds::DataWriter* Node::create_writer(const std::string& topic, dds::TopicDataType* type,
                                     dds::DataWriterListener* listener) {
  dds::Topic* dds_topic = find_or_create_topic(topic, type);
  auto* writer = publisher_->create_datawriter_with_profile(dds_topic, topic, listener);
  if (writer == nullptr) {
    throw NodeError(options_.dds_topic_profiles_file + ": no usable data_writer profile '" + topic +
                    "'");
  }
  return writer;
}

void Node::create_reader(const std::string& topic, dds::TopicDataType* type,
                         SubscriptionBase* subscription) {
  dds::Topic* dds_topic = find_or_create_topic(topic, type);
  auto* reader = subscriber_->create_datareader_with_profile(dds_topic, topic, subscription);
  if (reader == nullptr) {
    throw NodeError(options_.dds_topic_profiles_file + ": no usable data_reader profile '" + topic +
                    "'");
  }
  subscription->attach(reader);
}

void Node::every(double period, std::function<void()> callback) {
  const auto period_ns = s_to_ns(period);
  timers_.push_back(
      {period_ns, monotonic_ns() + static_cast<std::uint64_t>(period_ns), std::move(callback)});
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

void Node::request_stop() {
  stop_.store(true);
  wake();
}

void Node::process_inputs() {
  const std::uint64_t now = monotonic_ns();
  last_inputs_.resize(subscriptions_.size());
  bool changed = false;
  for (std::size_t i = 0; i < subscriptions_.size(); ++i) {
    subscriptions_[i]->process();
    InputStatus status = subscriptions_[i]->monitor().status(now);
    InputStatus& last = last_inputs_[i];
    const bool differs = status.stale != last.stale || status.reason != last.reason ||
                         status.received != last.received || status.writers != last.writers;
    last = std::move(status);
    if (differs) {
      changed = true;
      if (on_input_change_) on_input_change_(last);
    }
  }
  if (changed) publish_health(false);
}

void Node::publish_health(bool force) {
  std::vector<InputStatus> required;
  for (std::size_t i = 0; i < last_inputs_.size(); ++i) {
    if (required_[i]) required.push_back(last_inputs_[i]);
  }
  HealthReport report = assess_health(component_state_, component_reason_, required);
  const bool changed = report.state != health_->last.state || report.reason != health_->last.reason;
  if (!force && !changed) return;
  auto& sample = health_->sample;
  sample.header().stamp_ns(0);
  sample.state(to_idl(report.state));
  sample.reason(report.reason);
  sample.drops(drops_);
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
  }
  health_->publisher->publish(sample);
  health_->last = std::move(report);
  health_->last_publish_ns = monotonic_ns();
}

int Node::spin() {
  const std::int64_t health_period_ns = s_to_ns(options_.health_period);
  std::uint64_t next_health = monotonic_ns();

  std::uint64_t watchdog_usec = 0;
  std::uint64_t next_watchdog = UINT64_MAX;
  if (sd_watchdog_enabled(0, &watchdog_usec) > 0 && watchdog_usec > 0) {
    next_watchdog = monotonic_ns();
  }
  sd_notify(0, "READY=1");

  while (!stop_.load()) {
    std::uint64_t now = monotonic_ns();
    const std::uint64_t next_input_check = now + kInputCheckPeriodNs;
    process_inputs();
    for (auto& timer : timers_) {
      if (now >= timer.next_ns) {
        // Keep the phase; after an overrun skip the missed ticks instead of bursting.
        timer.next_ns += static_cast<std::uint64_t>(timer.period_ns);
        if (timer.next_ns <= now) timer.next_ns = now + static_cast<std::uint64_t>(timer.period_ns);
        timer.callback();
        if (stop_.load()) break;
      }
    }
    now = monotonic_ns();
    if (now >= next_health) {
      publish_health(true);
      next_health = now + static_cast<std::uint64_t>(health_period_ns);
    }
    if (now >= next_watchdog) {
      sd_notify(0, "WATCHDOG=1");
      next_watchdog = now + watchdog_usec * 1000 / 2;
    }

    std::uint64_t until = std::min({next_input_check, next_health, next_watchdog});
    for (const auto& timer : timers_) until = std::min(until, timer.next_ns);
    std::unique_lock<std::mutex> lock(mutex_);
    now = monotonic_ns();
    if (!woken_ && until > now && !stop_.load()) {
      wakeup_.wait_for(lock, std::chrono::nanoseconds(until - now), [this] { return woken_; });
    }
    woken_ = false;
  }
  sd_notify(0, "STOPPING=1");
  return 0;
}

}  // namespace aras::runtime
