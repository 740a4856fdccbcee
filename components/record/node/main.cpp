// aras-record: the logging module. Subscribes every selected bus topic through the runtime's
// untyped subscription and writes the samples as received into MCAP (one channel per topic, one
// omgidl schema per IDL type, cdr payloads; log time = receive time on the node's clock, publish
// time = the header's stamp). Flushes and closes the file on SIGINT or SIGTERM; killed, it
// leaves every completed chunk readable, and --recover rewrites such a file with a summary.
//   aras-record [--output FILE] [--topics PATTERN,...] [--meta KEY=VALUE]... [--config FILE]
//               [--set KEY=VALUE]...
//   aras-record --recover FILE --output FILE
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "aras/bus/topics.hpp"
#include "aras/mcap/reader.hpp"
#include "aras/mcap/writer.hpp"
#include "aras/record/idl_schema.hpp"
#include "aras/record/recorder.hpp"
#include "aras/runtime/cli.hpp"
#include "aras/runtime/node.hpp"
#include "aras/runtime/serialized.hpp"

namespace {

using aras::runtime::UserError;
namespace record = aras::record;

constexpr const char* kUsage =
    "usage: aras-record [--output FILE] [--topics PATTERN,...] [--meta KEY=VALUE]...\n"
    "                   [--config FILE] [--set KEY=VALUE]...\n"
    "       aras-record --recover FILE --output FILE";

struct Arguments {
  std::string config_file, output, recover;
  std::vector<std::string> topics, meta, sets;
};

std::uint64_t realtime_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000000ull +
         static_cast<std::uint64_t>(now.tv_nsec);
}

std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

std::map<std::string, std::string> metadata(const Arguments& args,
                                            const record::RecorderOptions& options,
                                            const aras::runtime::NodeOptions& node) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  std::string topics;
  for (const std::string& t : options.topics) topics += (topics.empty() ? "" : ",") + t;
  std::map<std::string, std::string> out{
      {"recorder", "aras-record"},
      {"build", std::string(ARAS_VERSION) + " " + ARAS_GIT_COMMIT},
      {"started", now_iso8601()},
      {"host", host},
      {"clock", std::string(aras::runtime::to_string(node.clock))},
      {"domain_id", std::to_string(node.domain_id)},
      {"topics", topics}};
  for (const std::string& m : args.meta) {
    const auto equals = m.find('=');
    if (equals == std::string::npos || equals == 0)
      throw UserError("--meta " + m + ": expected KEY=VALUE");
    out[m.substr(0, equals)] = m.substr(equals + 1);
  }
  return out;
}

int recover(const Arguments& args) {
  if (args.output.empty()) throw UserError("--recover: --output FILE names the rewritten file");
  if (args.output == args.recover) throw UserError("--recover: --output must be another file");
  aras::mcap::FileReadable in(args.recover);
  aras::mcap::FileWritable file(args.output);
  aras::mcap::WriterOptions options;
  options.library = "aras-record --recover";
  aras::mcap::Writer writer(file, options);
  std::map<std::uint16_t, std::uint16_t> schemas, channels;
  aras::mcap::ReadHandlers handlers;
  handlers.schema = [&](const aras::mcap::SchemaRecord& s) {
    schemas[s.id] = writer.add_schema(s.name, s.encoding, s.data);
  };
  handlers.channel = [&](const aras::mcap::ChannelRecord& c) {
    channels[c.id] = writer.add_channel(c.schema_id == 0 ? 0 : schemas.at(c.schema_id), c.topic,
                                        c.message_encoding, c.metadata);
  };
  handlers.message = [&](const aras::mcap::MessageRecord& m) {
    writer.write(channels.at(m.channel_id), m.sequence, m.log_time, m.publish_time, m.data, m.size);
  };
  handlers.metadata = [&](const aras::mcap::MetadataRecord& m) {
    writer.add_metadata(m.name, m.metadata);
  };
  const aras::mcap::ReadResult result = aras::mcap::read_records(in, handlers);
  writer.close();
  std::fprintf(
      stderr, "aras-record: %s: %llu messages in %llu chunks%s; wrote %s\n", args.recover.c_str(),
      static_cast<unsigned long long>(result.messages),
      static_cast<unsigned long long>(result.chunks),
      result.complete
          ? " (the file was complete)"
          : (", read up to byte " + std::to_string(result.end) + ": " + result.error).c_str(),
      args.output.c_str());
  return 0;
}

int run(const Arguments& args) {
  if (!args.recover.empty()) return recover(args);
  // Before the recorder's file thread exists: only the node's signal thread takes them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  const auto config = aras::runtime::ConfigNode::load_file(args.config_file);
  for (const std::string& set : args.sets) config.set(set);
  record::RecorderOptions options = record::load_recorder_options(config);
  const auto node_options = aras::runtime::load_node_options(config, "record");
  config.finish();
  if (!args.output.empty()) options.output = args.output;
  if (!args.topics.empty()) options.topics = args.topics;

  record::Recorder recorder(options, metadata(args, options, node_options));
  aras::runtime::Node node(node_options);
  std::size_t recorded = 0;
  // Log time is the receive time: on the wall clock in Unix time, so that viewers place the ride
  // in the calendar (the headers stay on the ECU's monotonic clock); on a simulated clock in
  // simulated time, the clock the headers were stamped on.
  const bool wall = node_options.clock == aras::runtime::ClockMode::kWall;
  for (const aras::runtime::TopicInfo& topic : aras::bus::kTopics) {
    const std::string name(topic.name);
    if (!aras::runtime::topic_matches(options.topics, name)) continue;
    const std::string schema = record::self_contained_idl(topic.idl_file, aras::runtime::idl_text);
    const std::size_t id =
        recorder.add_topic(name, std::string(topic.type_name), schema,
                           {{"qos", std::string(aras::runtime::to_string(topic.qos))},
                            {"producer", std::string(topic.producer)},
                            {"rate_hz", std::to_string(topic.rate_hz)}});
    node.subscribe_serialized(
        name, [&recorder, &node, id, wall](const aras::runtime::SerializedSample& s) {
          recorder.push(id, static_cast<std::uint32_t>(s.header.sequence_number),
                        wall ? realtime_ns() : node.now_ns(), s.header.stamp_ns, s.payload.data(),
                        s.payload.size());
        });
    ++recorded;
  }
  if (recorded == 0) throw UserError("--topics: no bus topic matches (see aras-topic list)");
  std::uint64_t dropped_before = 0;
  node.every(1.0, [&] {
    const record::RecorderCounts c = recorder.counts();
    node.set_metric("samples written", static_cast<double>(c.written));
    node.set_metric("samples dropped, queue full", static_cast<double>(c.dropped));
    node.set_metric("bytes written [B]", static_cast<double>(c.bytes));
    const std::string error = recorder.error();
    if (!error.empty()) {
      node.set_health(aras::runtime::HealthState::kFault, "recording stopped: " + error);
    } else if (c.dropped > dropped_before) {
      node.set_health(aras::runtime::HealthState::kDegraded,
                      std::to_string(c.dropped - dropped_before) +
                          " samples dropped in the last second: the queue was full");
    } else {
      node.set_health(aras::runtime::HealthState::kOk, "");
    }
    dropped_before = c.dropped;
  });
  const int code = node.spin();
  recorder.close();
  const record::RecorderCounts c = recorder.counts();
  std::fprintf(stderr,
               "aras-record: %s: %llu samples of %zu topics in %u file(s), %llu bytes, %llu "
               "dropped\n",
               c.file.c_str(), static_cast<unsigned long long>(c.written), recorded, c.files,
               static_cast<unsigned long long>(c.bytes),
               static_cast<unsigned long long>(c.dropped));
  if (!recorder.error().empty()) {
    std::fprintf(stderr, "aras-record: %s\n", recorder.error().c_str());
    return 1;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  const auto app = aras::runtime::make_cli("aras-record", kUsage);
  app->add_option("--output", args.output, "the MCAP file (default: the config's record.output)")
      ->type_name("FILE");
  app->add_option("--topics", args.topics, "topic patterns, '*' any characters (default: aras/*)")
      ->type_name("PATTERN,...")
      ->delimiter(',');
  app->add_option("--meta", args.meta, "a key of the file's ride metadata (scenario, vehicle...)")
      ->type_name("KEY=VALUE");
  app->add_option("--recover", args.recover,
                  "rewrite a file whose recorder was killed (no summary) into --output")
      ->type_name("FILE");
  aras::runtime::add_config_option(*app, args.config_file, "record/record.yaml");
  app->add_option("--set", args.sets, "replace a value of the file (KEY: section.key)")
      ->type_name("KEY=VALUE");
  return aras::runtime::run_cli(*app, argc, argv, [&] { return run(args); });
}
