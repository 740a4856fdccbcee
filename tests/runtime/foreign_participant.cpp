// A "foreign" DDS participant: another supplier's Fast DDS 2.9 process on the ARAS domain that
// registers NONE of the ARAS types (no aras headers, no register_all_types). It checks that our
// writers (every node writes aras/health, whose Health has sequence<InputStatus>) cannot crash a
// participant that discovers them (Fast DDS issue #3296).
//
//   foreign_participant [--mode MODE] [--duration S] [--min-writers N] [--topic T]
//                       [--dds-profiles FILE] [--profile NAME] [--domain ID]
//   MODE  bare        a participant without any listener, nothing else (writers are not counted)
//         plain       a participant whose listener only counts discovered writers
//         own         plus a writer and a reader of its own unrelated type on foreign/ping
//         discover    a generic tool: on_type_discovery builds a DataReader on TOPIC (default
//                     aras/health) with the DynamicType Fast DDS built from the writer's TypeObject
//         typelookup  a generic tool using TypeLookup: on_type_information_received calls
//                     register_remote_type() and builds a DataReader with the type it returns
//
// One JSON line per event on stdout, a "summary" line at the end; exit 0, or 3 if fewer than
// --min-writers writers of TOPIC were discovered (so a test can tell "did not crash" from "never
// saw our writers"), 2 on a usage error. A crash shows as death by a signal.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace types = eprosima::fastrtps::types;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

std::mutex g_print_mutex;
void print_line(const std::string& line) {
  std::lock_guard<std::mutex> lock(g_print_mutex);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

// The supplier's own, hand-written type (no TypeObject): struct Ping { unsigned long id; string
// text; }.
struct Ping {
  std::uint32_t id = 0;
  std::string text;
};

class PingType : public dds::TopicDataType {
 public:
  PingType() {
    setName("foreign::Ping");
    m_typeSize = 4 + 4 + 4 + 256;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    auto* ping = static_cast<Ping*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr ser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation =
        ser.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    try {
      ser.serialize_encapsulation();
      ser << ping->id << ping->text;
    } catch (eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<std::uint32_t>(ser.getSerializedDataLength());
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto* ping = static_cast<Ping*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr deser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                                 eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      deser.read_encapsulation();
      payload->encapsulation =
          deser.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      deser >> ping->id >> ping->text;
    } catch (eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() -> std::uint32_t {
      return static_cast<std::uint32_t>(4 + 4 + 4 + static_cast<Ping*>(data)->text.size() + 1 + 3);
    };
  }
  void* createData() override { return new Ping(); }
  void deleteData(void* data) override { delete static_cast<Ping*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

struct Options {
  std::string mode = "plain";
  std::string topic = "aras/health";
  std::string profiles_file;
  std::string profile = "aras_participant";
  int domain = -1;
  double duration = 3.0;
  int min_writers = 0;
};

struct Pending {
  std::string topic;
  std::string type_name;
  types::DynamicType_ptr type;
};

// What a generic diagnostic tool does with discovery: remember the writers, and the types it is
// handed, to build readers for them on its own thread.
class Listener : public dds::DomainParticipantListener {
 public:
  explicit Listener(const Options& options) : options_(options) {}

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const std::string topic = info.info.topicName().to_string();
    const bool alive = info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER;
    if (!alive) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (topic == options_.topic) writers_.insert(info.info.guid());
    }
    print_line(
        "{\"event\":\"writer\",\"topic\":" + json_string(topic) +
        ",\"type\":" + json_string(info.info.typeName().to_string()) +
        ",\"type_object\":" + (info.info.has_type() ? "true" : "false") + ",\"type_information\":" +
        (info.info.has_type_information() && info.info.type_information().assigned() ? "true"
                                                                                     : "false") +
        "}");
  }

  void on_type_discovery(dds::DomainParticipant*, const rtps::SampleIdentity&,
                         const eprosima::fastrtps::string_255& topic, const types::TypeIdentifier*,
                         const types::TypeObject*, types::DynamicType_ptr dyn_type) override {
    type_discoveries_.fetch_add(1);
    const std::string name = dyn_type ? dyn_type->get_name() : std::string();
    print_line("{\"event\":\"type_discovery\",\"topic\":" + json_string(topic.to_string()) +
               ",\"type\":" + json_string(name) +
               ",\"dynamic_type\":" + (dyn_type ? "true" : "false") + "}");
    if (options_.mode == "discover" && dyn_type) {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_.push_back({topic.to_string(), name, dyn_type});
    }
  }

  void on_type_information_received(dds::DomainParticipant* participant,
                                    const eprosima::fastrtps::string_255 topic_name,
                                    const eprosima::fastrtps::string_255 type_name,
                                    const types::TypeInformation& type_information) override {
    type_informations_.fetch_add(1);
    print_line("{\"event\":\"type_information\",\"topic\":" + json_string(topic_name.to_string()) +
               ",\"type\":" + json_string(type_name.to_string()) + "}");
    if (options_.mode != "typelookup" || topic_name.to_string() != options_.topic) return;
    const std::string topic = topic_name.to_string();
    std::function<void(const std::string&, const types::DynamicType_ptr)> callback =
        [this, topic](const std::string& name, const types::DynamicType_ptr type) {
          print_line("{\"event\":\"remote_type\",\"type\":" + json_string(name) +
                     ",\"dynamic_type\":" + (type ? "true" : "false") + "}");
          if (!type) return;
          std::lock_guard<std::mutex> lock(mutex_);
          pending_.push_back({topic, name, type});
        };
    const ReturnCode_t ret =
        participant->register_remote_type(type_information, type_name.to_string(), callback);
    print_line(
        "{\"event\":\"register_remote_type\",\"type\":" + json_string(type_name.to_string()) +
        ",\"return_code\":" + std::to_string(ret()) + "}");
  }

  std::vector<Pending> take_pending() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Pending> out;
    out.swap(pending_);
    return out;
  }
  std::size_t writers() {
    std::lock_guard<std::mutex> lock(mutex_);
    return writers_.size();
  }
  std::uint32_t type_discoveries() const { return type_discoveries_.load(); }
  std::uint32_t type_informations() const { return type_informations_.load(); }

 private:
  const Options& options_;
  std::mutex mutex_;
  std::set<rtps::GUID_t> writers_;
  std::vector<Pending> pending_;
  std::atomic<std::uint32_t> type_discoveries_{0};
  std::atomic<std::uint32_t> type_informations_{0};
};

struct DynamicReader {
  std::string topic;
  types::DynamicType_ptr type;
  dds::DataReader* reader = nullptr;
  types::DynamicData* data = nullptr;
};

// Summary of one dynamic sample the way a generic tool could show it: the member count, and for
// a struct with a string member "component_name" and a sequence member "inputs", those.
std::string describe(types::DynamicData* data) {
  std::string out = "\"members\":" + std::to_string(data->get_item_count());
  const types::MemberId name_id = data->get_member_id_by_name("component_name");
  if (name_id != MEMBER_ID_INVALID) {
    std::string name;
    if (data->get_string_value(name, name_id) == ReturnCode_t::RETCODE_OK) {
      out += ",\"component_name\":" + json_string(name);
    }
  }
  const types::MemberId inputs_id = data->get_member_id_by_name("inputs");
  if (inputs_id != MEMBER_ID_INVALID) {
    if (types::DynamicData* inputs = data->loan_value(inputs_id)) {
      out += ",\"inputs\":" + std::to_string(inputs->get_item_count());
      data->return_loaned_value(inputs);
    }
  }
  return out;
}

int run(const Options& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!options.profiles_file.empty()) {
    if (factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK ||
        factory->get_participant_qos_from_profile(options.profile, qos) !=
            ReturnCode_t::RETCODE_OK) {
      std::fprintf(stderr, "foreign_participant: %s: no participant profile '%s'\n",
                   options.profiles_file.c_str(), options.profile.c_str());
      return 2;
    }
  }
  qos.name("foreign/" + options.mode);
  if (options.mode == "typelookup") {
    qos.wire_protocol().builtin.typelookup_config.use_client = true;
    qos.wire_protocol().builtin.typelookup_config.use_server = true;
  }
  const int domain = options.domain >= 0 ? options.domain : 0;

  Listener listener(options);
  dds::DomainParticipant* participant = factory->create_participant(
      static_cast<dds::DomainId_t>(domain), qos, options.mode == "bare" ? nullptr : &listener,
      dds::StatusMask::none());
  if (participant == nullptr) {
    std::fprintf(stderr, "foreign_participant: cannot create participant\n");
    return 1;
  }
  print_line("{\"event\":\"ready\",\"mode\":" + json_string(options.mode) +
             ",\"pid\":" + std::to_string(getpid()) + "}");

  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::Subscriber* subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataWriter* ping_writer = nullptr;
  dds::DataReader* ping_reader = nullptr;
  if (options.mode == "own") {
    dds::TypeSupport ping_type(new PingType());
    ping_type.register_type(participant);
    dds::Topic* topic = participant->create_topic("foreign/ping", ping_type.get_type_name(),
                                                  dds::TOPIC_QOS_DEFAULT);
    ping_writer = publisher->create_datawriter(topic, dds::DATAWRITER_QOS_DEFAULT);
    ping_reader = subscriber->create_datareader(topic, dds::DATAREADER_QOS_DEFAULT);
  }

  std::vector<DynamicReader> readers;
  std::uint64_t samples = 0;
  std::uint32_t pings = 0;
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<long>(options.duration * 1000));
  while (!g_stop.load() && std::chrono::steady_clock::now() < until) {
    for (Pending& pending : listener.take_pending()) {
      bool have = false;
      for (const auto& r : readers) have |= r.topic == pending.topic;
      if (have) continue;
      // What a generic tool does with a discovered type: register it and read the topic.
      dds::TypeSupport support(new types::DynamicPubSubType(pending.type));
      if (support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        print_line("{\"event\":\"register_failed\",\"type\":" + json_string(pending.type_name) +
                   "}");
        continue;
      }
      dds::Topic* topic =
          participant->create_topic(pending.topic, support.get_type_name(), dds::TOPIC_QOS_DEFAULT);
      dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
      rqos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      rqos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      DynamicReader r;
      r.topic = pending.topic;
      r.type = pending.type;
      r.reader = topic ? subscriber->create_datareader(topic, rqos) : nullptr;
      r.data = types::DynamicDataFactory::get_instance()->create_data(pending.type);
      print_line("{\"event\":\"reader\",\"topic\":" + json_string(pending.topic) +
                 ",\"type\":" + json_string(pending.type_name) +
                 ",\"created\":" + (r.reader ? "true" : "false") + "}");
      if (r.reader) readers.push_back(r);
    }
    for (auto& r : readers) {
      dds::SampleInfo info;
      while (r.reader->take_next_sample(r.data, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        ++samples;
        print_line("{\"event\":\"sample\",\"topic\":" + json_string(r.topic) + "," +
                   describe(r.data) + "}");
      }
    }
    if (ping_writer != nullptr) {
      Ping ping;
      ping.id = pings++;
      ping.text = "ping";
      ping_writer->write(&ping);
      Ping in;
      dds::SampleInfo info;
      while (ping_reader->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  const std::size_t writers = listener.writers();
  print_line("{\"event\":\"summary\",\"mode\":" + json_string(options.mode) + ",\"topic\":" +
             json_string(options.topic) + ",\"writers\":" + std::to_string(writers) +
             ",\"type_discoveries\":" + std::to_string(listener.type_discoveries()) +
             ",\"type_informations\":" + std::to_string(listener.type_informations()) +
             ",\"readers\":" + std::to_string(readers.size()) +
             ",\"samples\":" + std::to_string(samples) + "}");
  for (auto& r : readers) types::DynamicDataFactory::get_instance()->delete_data(r.data);
  participant->set_listener(nullptr);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  if (options.mode == "bare") return 0;  // no listener: nothing to count
  return static_cast<int>(writers) < options.min_writers ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Options options;
  if (const char* file = std::getenv("ARAS_DDS_PROFILES"); file && *file)
    options.profiles_file = file;
  if (const char* domain = std::getenv("ARAS_DOMAIN_ID"); domain && *domain)
    options.domain = std::atoi(domain);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--mode" && has_value) {
      options.mode = argv[++i];
    } else if (arg == "--topic" && has_value) {
      options.topic = argv[++i];
    } else if (arg == "--duration" && has_value) {
      options.duration = std::atof(argv[++i]);
    } else if (arg == "--min-writers" && has_value) {
      options.min_writers = std::atoi(argv[++i]);
    } else if (arg == "--dds-profiles" && has_value) {
      options.profiles_file = argv[++i];
    } else if (arg == "--profile" && has_value) {
      options.profile = argv[++i];
    } else if (arg == "--domain" && has_value) {
      options.domain = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "foreign_participant: bad argument %s\n", arg.c_str());
      return 2;
    }
  }
  if (options.mode != "bare" && options.mode != "plain" && options.mode != "own" &&
      options.mode != "discover" && options.mode != "typelookup") {
    std::fprintf(stderr, "foreign_participant: unknown mode %s\n", options.mode.c_str());
    return 2;
  }
  return run(options);
}
