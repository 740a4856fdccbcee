#include "aras/runtime/participant.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "aras/msg/register_all_types.hpp"
#include "aras/runtime/files.hpp"
#include "aras/runtime/log.hpp"
#include "aras/runtime/numbers.hpp"
#include "aras/runtime/paths.hpp"
#include "aras/runtime/security.hpp"
#include "aras/runtime/shared_memory.hpp"

namespace aras::runtime {

namespace dds = eprosima::fastdds::dds;

void without_type_objects(dds::TypeSupport& support) {
  // Fast DDS 2.9.1 builds the complete type of every remote endpoint whose discovery data
  // carries a TypeObject, and crashes (issue #3296) on a sequence of a struct it has not
  // registered (Health's sequence<InputStatus>): any other supplier's process on the domain that
  // has not registered our types would die on discovering us. Endpoints then match by type name
  // alone; our own tools take the types from the IDL (register_all_types).
  support->auto_fill_type_object(false);
  support->auto_fill_type_information(false);
}

void keep_every_sample(dds::DataReaderQos& qos) {
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = std::max(qos.history().depth, kDeepHistoryDepth);
}

void make_room_for_instances(dds::DataReaderQos& qos) {
  auto& limits = qos.resource_limits();
  if (qos.history().kind == dds::KEEP_LAST_HISTORY_QOS)
    limits.max_samples_per_instance = qos.history().depth;
  limits.max_instances = kMaxInstances;
  limits.max_samples = kMaxInstances * limits.max_samples_per_instance;
}

namespace {

// Fast DDS's log in the project's format, instead of its own coloured lines on stdout.
class FastDdsLog final : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using Kind = eprosima::fastdds::dds::Log::Kind;
    const LogLevel level = entry.kind == Kind::Error     ? LogLevel::kError
                           : entry.kind == Kind::Warning ? LogLevel::kWarning
                                                         : LogLevel::kDebug;
    const std::string category = entry.context.category ? entry.context.category : "";
    log(level, "Fast DDS " + category + ": " + entry.message);
  }
};

void route_fast_dds_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    using eprosima::fastdds::dds::Log;
    Log::ClearConsumers();
    Log::RegisterConsumer(std::make_unique<FastDdsLog>());
    Log::SetVerbosity(log_enabled(LogLevel::kDebug) ? Log::Kind::Info : Log::Kind::Warning);
  });
}

}  // namespace

std::string default_dds_profiles_file() { return config_dir() + "/dds/aras_profiles.xml"; }

std::string security_identity(const NodeOptions& options) {
  return options.dds_identity.empty() ? options.component : options.dds_identity;
}

std::string default_dds_topic_profiles_file() {
  return generated_config_dir() + "/dds/aras_topics.xml";
}

NodeOptions load_node_options(const ConfigNode& config, const std::string& component) {
  NodeOptions options;
  options.component = component;
  options.dds_profiles_file = default_dds_profiles_file();
  options.dds_topic_profiles_file = default_dds_topic_profiles_file();
  // Where each profile file was named, for the error when it cannot be read.
  std::string profiles_from = "the default dds_profiles";
  std::string topic_profiles_from = "the default dds_topic_profiles";
  std::string participant_profiles_from;
  if (config.has("node")) {
    const ConfigNode node = config.child("node");
    const auto file_option = [&](const char* key, std::string& file, std::string& from) {
      if (!node.has(key)) return;
      file = node.text(key);
      from = node.where(key);
    };
    file_option("dds_profiles", options.dds_profiles_file, profiles_from);
    file_option("dds_topic_profiles", options.dds_topic_profiles_file, topic_profiles_from);
    file_option("dds_participant_profiles", options.participant_profiles_file,
                participant_profiles_from);
    options.participant_profile =
        node.text_or("dds_participant_profile", options.participant_profile);
    options.domain_id = static_cast<std::uint32_t>(node.integer_or("domain_id", 0, 0, 232));
    options.health_period = node.number_or("health_period", options.health_period, 0.05, 60.0);
    options.startup_timeout =
        node.number_or("startup_timeout", options.startup_timeout, 0.01, 600.0);
    if (node.has("clock")) {
      parse_clock_mode(node.choice("clock", {"wall", "sim", "lockstep"}), options.clock);
    }
    options.lockstep_timeout =
        node.number_or("lockstep_timeout", options.lockstep_timeout, 0.1, 3600.0);
  }
  const auto file_override = [](const char* variable, std::string& file, std::string& from) {
    if (const char* value = std::getenv(variable); value && *value) {
      file = value;
      from = variable;
    }
  };
  file_override("ARAS_DDS_PROFILES", options.dds_profiles_file, profiles_from);
  file_override("ARAS_DDS_TOPIC_PROFILES", options.dds_topic_profiles_file, topic_profiles_from);
  file_override("ARAS_DDS_PARTICIPANT_PROFILES", options.participant_profiles_file,
                participant_profiles_from);
  for (const auto& [file, from] :
       {std::pair{&options.dds_profiles_file, &profiles_from},
        {&options.dds_topic_profiles_file, &topic_profiles_from},
        {&options.participant_profiles_file, &participant_profiles_from}}) {
    if (file->empty()) continue;
    if (const std::string why = why_unreadable(*file); !why.empty())
      throw ConfigError(*from + ": " + *file + ": " + why);
  }
  if (const char* name = std::getenv("ARAS_DDS_PARTICIPANT_PROFILE"); name && *name) {
    options.participant_profile = name;
  }
  if (const char* dir = std::getenv("ARAS_DDS_SECURITY"); dir && *dir) options.dds_security = dir;
  if (const char* identity = std::getenv("ARAS_DDS_IDENTITY"); identity && *identity) {
    options.dds_identity = identity;
  }
  if (const char* domain = std::getenv("ARAS_DOMAIN_ID"); domain && *domain) {
    const std::optional<std::int64_t> value = parse_decimal_integer(domain);
    if (!value || *value < 0 || *value > 232) {
      throw ConfigError(std::string("ARAS_DOMAIN_ID: '") + domain + "' is not a domain id 0..232");
    }
    options.domain_id = static_cast<std::uint32_t>(*value);
  }
  if (const char* clock = std::getenv("ARAS_CLOCK"); clock && *clock) {
    if (!parse_clock_mode(clock, options.clock)) {
      throw ConfigError(std::string("ARAS_CLOCK: '") + clock + "' is not wall, sim or lockstep");
    }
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
  route_fast_dds_log();
  // Below this, Fast DDS fails inside its own code, and on the way out trips an assertion that
  // aborts the process without a word of why.
  constexpr rlim_t kParticipantAddressSpace = 160ull << 20;  // measured: 117 MiB fails [B]
  if (rlimit limit{}; getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
                      limit.rlim_cur < kParticipantAddressSpace) {
    throw std::runtime_error("out of memory: the address-space limit (ulimit -v) of " +
                             std::to_string(limit.rlim_cur >> 20) + " MiB is below the " +
                             std::to_string(kParticipantAddressSpace >> 20) +
                             " MiB a DDS participant needs");
  }
  // Before our own participant makes files there: those of processes that died unclosed.
  if (const StaleSharedMemory stale = remove_stale_shared_memory(); stale.files > 0) {
    log(LogLevel::kInfo, "removed " + std::to_string(stale.files) +
                             " shared-memory files of dead DDS participants (" +
                             std::to_string(stale.bytes / 1024) + " KiB) from /dev/shm");
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const auto load = [factory](const std::string& file) {
    if (const std::string why = why_unreadable(file); !why.empty()) {
      throw ConfigError(file + ": " + why + " (Fast DDS XML profiles)");
    }
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw ConfigError(file + ": not valid Fast DDS XML profiles");
    }
  };
  load(options.dds_topic_profiles_file);
  load(options.dds_profiles_file);
  if (!options.participant_profiles_file.empty()) load(options.participant_profiles_file);
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw ConfigError(options.dds_profiles_file + ": no participant profile '" +
                      options.participant_profile + "'");
  }
  qos.name("aras/" + options.component);
  if (!options.dds_security.empty()) {
    for (auto& [name, value] : security_properties(security_files(
             options.dds_security, security_identity(options), "ARAS_DDS_SECURITY"))) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  // Discovery callbacks only: a listener taking status events too would take data_on_readers
  // from every reader's on_data_available.
  auto* participant =
      factory->create_participant(options.domain_id, qos, listener, dds::StatusMask::none());
  if (participant == nullptr) {
    throw NodeError("cannot create DDS participant on domain " + std::to_string(options.domain_id) +
                    " with profile '" + options.participant_profile + "' of " +
                    options.dds_profiles_file);
  }
  return participant;
}

void delete_participant(dds::DomainParticipant*& participant) {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  participant = nullptr;
}

}  // namespace aras::runtime
