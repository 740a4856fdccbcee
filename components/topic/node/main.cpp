// aras-topic: inspect the ARAS bus the way `ros2 topic` inspects a ROS graph.
//   aras-topic list [--wait S] [--json]
//   aras-topic echo TOPIC [--count N] [--json] [--timeout S] [--stamp]
//   aras-topic hz TOPIC [--window N] [--duration S] [--json]
// Common options: --dds-profiles FILE, --domain ID (default: $ARAS_DDS_PROFILES, $ARAS_DOMAIN_ID).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "aras/runtime/bus.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/clock.hpp"
#include "aras/runtime/json.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/sample_json.hpp"
#include "aras/runtime/serialized.hpp"
#include "aras/topic/rate_meter.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
using aras::runtime::Json;
using aras::runtime::monotonic_ns;

std::atomic<bool> g_stop{false};

// Seconds since 1970 on the system clock: the clock CAN receive timestamps (SO_TIMESTAMP) use.
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
void on_signal(int) { g_stop.store(true); }

constexpr const char* kUsage =
    "usage: aras-topic list [--wait S] [--json]\n"
    "       aras-topic echo TOPIC [--count N] [--json] [--timeout S] [--stamp]\n"
    "       aras-topic hz TOPIC [--window N] [--duration S] [--json]\n"
    "common options: --dds-profiles FILE  --domain ID";

struct Arguments {
  std::string command;
  std::string topic;
  bool json = false;
  bool stamp = false;  // echo: add when each sample was taken from the reader
  std::optional<std::uint64_t> count;
  std::optional<double> timeout;   // [s]
  std::optional<double> duration;  // [s]
  double wait = 1.0;               // [s]
  std::size_t window = 100;
  std::optional<std::string> dds_profiles;
  std::optional<std::uint32_t> domain;
};

std::unique_ptr<CLI::App> command_line(Arguments& args) {
  using aras::runtime::integer_in;
  using aras::runtime::number_in;
  auto app = aras::runtime::make_cli("aras-topic", kUsage);
  app->add_option("--dds-profiles", args.dds_profiles,
                  "Fast DDS XML profiles (default: "
                  "$ARAS_DDS_PROFILES, else config/dds/aras_profiles.xml)")
      ->type_name("FILE");
  app->add_option("--domain", args.domain, "DDS domain (default: $ARAS_DOMAIN_ID, else 0)")
      ->type_name("ID")
      ->check(integer_in(0, 232));
  CLI::App* list = app->add_subcommand("list", "bus topics with live writer and reader counts");
  list->add_option("--wait", args.wait, "discovery time [s]")
      ->type_name("S")
      ->check(number_in(0.0, 600.0));
  CLI::App* echo = app->add_subcommand("echo", "print the samples of a topic");
  echo->add_option("--count", args.count, "stop after N samples")
      ->type_name("N")
      ->check(integer_in(1, 1'000'000'000'000));
  echo->add_option("--timeout", args.timeout, "exit 1 unless N samples arrive within S [s]")
      ->type_name("S")
      ->check(number_in(0.0, 1e6));
  echo->add_flag(
      "--stamp", args.stamp,
      "add received_time, when the sample was taken (wall clock, seconds since 1970), to "
      "each sample: to time the bus against other observers on this machine");
  CLI::App* hz = app->add_subcommand("hz", "the rate of a topic, once a second");
  hz->add_option("--window", args.window, "intervals the rate is measured over")
      ->type_name("N")
      ->check(integer_in(1, 1'000'000));
  hz->add_option("--duration", args.duration, "stop after S [s]")
      ->type_name("S")
      ->check(number_in(0.0, 1e6));
  for (CLI::App* command : {list, echo, hz}) {
    command->add_flag("--json", args.json, "one JSON object per line");
  }
  for (CLI::App* command : {echo, hz}) {
    command->add_option("TOPIC", args.topic, "a topic of the ARAS bus")
        ->required()
        ->check([](const std::string& topic) {
          return aras::runtime::find_bus_topic(topic) != nullptr
                     ? std::string()
                     : "'" + topic + "' is not a topic of the ARAS bus (see aras-topic list)";
        });
  }
  return app;
}

aras::runtime::NodeOptions participant_options(const Arguments& args) {
  aras::runtime::NodeOptions options = aras::runtime::load_node_options(
      aras::runtime::ConfigNode::from_string("", "(defaults)"), "topic-tool");
  if (args.dds_profiles) options.dds_profiles_file = *args.dds_profiles;
  if (args.domain) options.domain_id = *args.domain;
  return options;
}

// Counts the live writers and readers of every topic seen by discovery.
class DiscoveryListener : public dds::DomainParticipantListener {
 public:
  struct Endpoints {
    std::string type_name;
    std::map<eprosima::fastrtps::rtps::GUID_t, bool> writers;
    std::map<eprosima::fastrtps::rtps::GUID_t, bool> readers;
  };

  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    record(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           info.status != Status::REMOVED_WRITER, true);
  }
  void on_subscriber_discovery(dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERY_STATUS;
    record(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           info.status != Status::REMOVED_READER, false);
  }
  std::map<std::string, Endpoints> snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    return topics_;
  }

 private:
  void record(const std::string& topic, const std::string& type,
              const eprosima::fastrtps::rtps::GUID_t& guid, bool alive, bool writer) {
    std::lock_guard<std::mutex> lock(mutex_);
    Endpoints& endpoints = topics_[topic];
    endpoints.type_name = type;
    auto& side = writer ? endpoints.writers : endpoints.readers;
    if (alive) {
      side[guid] = true;
    } else {
      side.erase(guid);
    }
  }
  std::mutex mutex_;
  std::map<std::string, Endpoints> topics_;
};

int run_list(const Arguments& args) {
  DiscoveryListener listener;
  dds::DomainParticipant* participant =
      aras::runtime::create_participant(participant_options(args), &listener);
  const std::uint64_t until = monotonic_ns() + static_cast<std::uint64_t>(args.wait * 1e9);
  while (!g_stop.load() && monotonic_ns() < until) {
    timespec pause{0, 20'000'000};
    nanosleep(&pause, nullptr);
  }
  const auto seen = listener.snapshot();
  aras::runtime::delete_participant(participant);

  auto counts = [&](const std::string& topic) {
    const auto found = seen.find(topic);
    if (found == seen.end()) return std::pair<std::size_t, std::size_t>{0, 0};
    return std::pair{found->second.writers.size(), found->second.readers.size()};
  };
  std::vector<std::string> extra;
  for (const auto& [topic, endpoints] : seen) {
    if (aras::runtime::find_bus_topic(topic) == nullptr &&
        (!endpoints.writers.empty() || !endpoints.readers.empty())) {
      extra.push_back(topic);
    }
  }
  if (args.json) {
    for (const auto& topic : aras::bus::kTopics) {
      const auto [writers, readers] = counts(std::string(topic.name));
      const Json out = {{"topic", topic.name},
                        {"type", topic.type_name},
                        {"producer", topic.producer},
                        {"rate_hz", topic.rate_hz},
                        {"qos", aras::runtime::to_string(topic.qos)},
                        {"writers", writers},
                        {"readers", readers}};
      std::cout << aras::runtime::dump_json(out) << "\n";
    }
    for (const auto& topic : extra) {
      const auto [writers, readers] = counts(topic);
      const Json out = {{"topic", topic},
                        {"type", seen.at(topic).type_name},
                        {"writers", writers},
                        {"readers", readers}};
      std::cout << aras::runtime::dump_json(out) << "\n";
    }
    return 0;
  }
  std::printf("%-22s %-28s %8s  %-9s %7s %7s  %s\n", "TOPIC", "TYPE", "RATE", "QOS", "WRITERS",
              "READERS", "PRODUCER");
  for (const auto& topic : aras::bus::kTopics) {
    const auto [writers, readers] = counts(std::string(topic.name));
    std::printf("%-22s %-28s %5.0f Hz  %-9s %7zu %7zu  %s\n", std::string(topic.name).c_str(),
                std::string(topic.type_name).c_str(), topic.rate_hz,
                std::string(aras::runtime::to_string(topic.qos)).c_str(), writers, readers,
                std::string(topic.producer).c_str());
  }
  for (const auto& topic : extra) {
    const auto [writers, readers] = counts(topic);
    std::printf("%-22s %-28s %8s  %-9s %7zu %7zu  (not an ARAS bus topic)\n", topic.c_str(),
                seen.at(topic).type_name.c_str(), "-", "-", writers, readers);
  }
  return 0;
}

// A reader of one bus topic with its own QoS profile, delivering serialized samples: it decodes
// nothing it is not asked to print (hz counts, echo decodes through SampleJson).
class TopicReader {
 public:
  explicit TopicReader(const Arguments& args)
      : type_(*aras::runtime::find_bus_type(args.topic)),
        participant_(aras::runtime::create_participant(participant_options(args))) {
    dds::TypeSupport support(new aras::runtime::SerializedPubSubType(type_));
    aras::runtime::without_type_objects(support);
    support.register_type(participant_);
    topic_ =
        participant_->create_topic(args.topic, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (topic_ == nullptr || subscriber_ == nullptr) {
      throw std::runtime_error("cannot create topic " + args.topic);
    }
    // The topic's own profile, but no deadline: a tool judges no freshness, and a reader
    // requesting none matches every writer, whatever deadline it offers. A deep history: echo
    // prints, and hz counts, every sample of a writer in lockstep, faster than real time too.
    dds::DataReaderQos qos;
    if (subscriber_->get_datareader_qos_from_profile(args.topic, qos) == ReturnCode_t::RETCODE_OK) {
      qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
      aras::runtime::keep_every_sample(qos);
      if (support->m_isGetKeyDefined) aras::runtime::make_room_for_instances(qos);
      reader_ = subscriber_->create_datareader(topic_, qos, &listener_);
    }
    if (reader_ == nullptr) {
      // Before listener_ goes with this half-built object: the participant's threads call it.
      aras::runtime::delete_participant(participant_);
      const aras::runtime::NodeOptions options = participant_options(args);
      throw std::runtime_error(
          options.dds_security.empty()
              ? "no usable data_reader profile '" + args.topic + "'"
              : "cannot create a reader of " + args.topic + ": DDS-Security (" +
                    options.dds_security + ") does not grant it to '" +
                    aras::runtime::security_identity(options) + "', or its profile is unusable");
    }
  }
  ~TopicReader() { aras::runtime::delete_participant(participant_); }

  // Waits up to `wait_ns` for a sample; true with sample() filled when one arrived.
  bool next(std::uint64_t wait_ns) {
    dds::SampleInfo info;
    while (true) {
      if (reader_->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) return true;
        continue;
      }
      if (wait_ns == 0) return false;
      const eprosima::fastrtps::Duration_t wait(0, static_cast<std::uint32_t>(wait_ns));
      if (!reader_->wait_for_unread_message(wait)) return false;
      wait_ns = 0;
    }
  }
  const aras::runtime::SerializedSample& sample() const { return sample_; }

 private:
  const aras::runtime::BusType& type_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Topic* topic_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  dds::DataReaderListener listener_;  // no-op: keeps Fast DDS from calling a null listener
  aras::runtime::SerializedSample sample_;
};

int run_echo(const Arguments& args) {
  TopicReader reader(args);
  aras::runtime::SampleJson decoder(args.topic);
  const std::uint64_t start = monotonic_ns();
  std::uint64_t printed = 0;
  Json out;
  while (!g_stop.load()) {
    if (args.timeout && monotonic_ns() - start > static_cast<std::uint64_t>(*args.timeout * 1e9)) {
      std::fprintf(stderr, "aras-topic: %s: %llu of %llu samples within %.1f s\n",
                   args.topic.c_str(), static_cast<unsigned long long>(printed),
                   static_cast<unsigned long long>(args.count.value_or(1)), *args.timeout);
      return 1;
    }
    if (!reader.next(100'000'000)) continue;
    const double received = wall_seconds();
    if (!decoder.decode(reader.sample().payload, out)) continue;
    if (args.stamp) out["received_time"] = received;
    std::cout << aras::runtime::dump_json(out, args.json ? -1 : 2) << (args.json ? "\n" : "\n---\n")
              << std::flush;
    if (args.count && ++printed >= *args.count) break;
  }
  return 0;
}

int run_hz(const Arguments& args) {
  TopicReader reader(args);
  aras::topic::RateMeter meter(args.window);
  const std::uint64_t start = monotonic_ns();
  std::uint64_t next_report = start + 1'000'000'000ULL;
  while (!g_stop.load()) {
    const std::uint64_t now = monotonic_ns();
    if (args.duration && now - start >= static_cast<std::uint64_t>(*args.duration * 1e9)) break;
    if (reader.next(
            std::min<std::uint64_t>(next_report - std::min(next_report, now) + 1, 100'000'000))) {
      meter.on_sample(monotonic_ns());
    }
    if (monotonic_ns() < next_report) continue;
    next_report += 1'000'000'000ULL;
    const auto stats = meter.stats();
    if (args.json) {
      const Json out = {{"topic", args.topic},
                        {"rate_hz", stats.rate},
                        {"min_period", stats.min_period},
                        {"max_period", stats.max_period},
                        {"std_period", stats.std_period},
                        {"window", stats.intervals},
                        {"samples", meter.samples()}};
      std::cout << aras::runtime::dump_json(out) << "\n" << std::flush;
    } else if (stats.intervals == 0) {
      std::printf("%s: no new samples\n", args.topic.c_str());
    } else {
      std::printf("%s: average rate %.3f Hz  min %.4f s  max %.4f s  std dev %.5f s  window %zu\n",
                  args.topic.c_str(), stats.rate, stats.min_period, stats.max_period,
                  stats.std_period, stats.intervals);
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Arguments args;
  const auto app = command_line(args);
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    args.command = app->get_subcommands().front()->get_name();
    if (args.command == "list") return run_list(args);
    if (args.command == "echo") return run_echo(args);
    return run_hz(args);
  });
}
