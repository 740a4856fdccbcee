// The recorder's core on temporary files: topic selection, the schemas' self-contained IDL, a
// full queue counted, rotation into files each complete in itself, its options.
#include "aras/record/recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "aras/mcap/reader.hpp"
#include "aras/record/idl_schema.hpp"
#include "aras/runtime/bus.hpp"

namespace aras::record {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "aras_record_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

mcap::ReadResult read_file(const std::string& path, std::uint64_t* messages = nullptr) {
  mcap::FileReadable in(path);
  mcap::ReadHandlers handlers;
  std::uint64_t count = 0;
  handlers.message = [&](const mcap::MessageRecord&) { ++count; };
  const mcap::ReadResult r = mcap::read_records(in, handlers);
  if (messages != nullptr) *messages = count;
  return r;
}

TEST(TopicSelection, PatternsMatchWholeNames) {
  EXPECT_TRUE(runtime::topic_matches({"aras/*"}, "aras/sensor/imu"));
  EXPECT_TRUE(runtime::topic_matches({"aras/sensor/*", "aras/warning"}, "aras/warning"));
  EXPECT_FALSE(runtime::topic_matches({"aras/sensor/*"}, "aras/state/vehicle"));
  EXPECT_TRUE(runtime::topic_matches({"aras/sensor/im?"}, "aras/sensor/imu"));
  EXPECT_FALSE(runtime::topic_matches({"aras/sensor"}, "aras/sensor/imu"));
}

TEST(IdlSchema, IncludesInlinedOnceWithoutPreprocessorLines) {
  const std::map<std::string, std::string> files{
      {"common.idl", "#ifndef C\n#define C\nmodule m { struct Header { long s; }; };\n#endif\n"},
      {"a.idl", "#include \"common.idl\"\nmodule m { struct A { Header h; }; };\n"},
      {"b.idl", "#include \"common.idl\"\n#include \"a.idl\"\nmodule m { struct B { A a; }; };\n"},
      {"loop.idl", "#include \"loop.idl\"\n"}};
  const auto text_of = [&](std::string_view f) -> std::string_view {
    const auto it = files.find(std::string(f));
    return it == files.end() ? std::string_view() : std::string_view(it->second);
  };
  const std::string b = self_contained_idl("b.idl", text_of);
  EXPECT_EQ(b.find('#'), std::string::npos) << b;
  const auto header = b.find("struct Header"), a = b.find("struct A"), bb = b.find("struct B");
  EXPECT_LT(header, a);
  EXPECT_LT(a, bb);
  EXPECT_EQ(b.find("struct Header", header + 1), std::string::npos) << "common.idl once";
  EXPECT_THROW(self_contained_idl("loop.idl", text_of), std::runtime_error);
  EXPECT_THROW(self_contained_idl("none.idl", text_of), std::runtime_error);
}

TEST(Recorder, AFullQueueDropsAndCountsNeverLosesSilently) {
  RecorderOptions options;
  options.output = temp_path("full.mcap");
  options.queue_capacity = 16;
  std::uint64_t pushed = 0, accepted = 0;
  {
    Recorder recorder(options, {{"scenario", "unit"}});
    const std::size_t t =
        recorder.add_topic("aras/a", "m::A", "module m { struct A { long x; }; };", {});
    std::vector<std::uint8_t> payload(2000, 1);
    for (; pushed < 20000; ++pushed)
      accepted += recorder.push(t, static_cast<std::uint32_t>(pushed), pushed * 1000, pushed * 1000,
                                payload.data(), payload.size());
    recorder.close();
    const RecorderCounts c = recorder.counts();
    EXPECT_EQ(c.written, accepted);
    EXPECT_EQ(c.written + c.dropped, pushed) << "every sample written or counted";
    EXPECT_GT(c.dropped, 0u) << "20000 samples into a queue of 16 outrun the file";
    EXPECT_TRUE(recorder.error().empty()) << recorder.error();
  }
  std::uint64_t messages = 0;
  const mcap::ReadResult r = read_file(options.output, &messages);
  EXPECT_TRUE(r.complete) << r.error;
  EXPECT_EQ(messages, accepted);
}

// The payload room is shared and wraps: samples of any size, most larger than sample_reserve,
// come out byte for byte and in order, and one larger than the whole room is dropped, counted.
TEST(Recorder, SamplesOfAnySizeShareTheQueuesBytesAndComeOutIntact) {
  RecorderOptions options;
  options.output = temp_path("sizes.mcap");
  options.queue_capacity = 16;
  options.sample_reserve = 256;  // 4 KiB of payload room
  std::vector<std::vector<std::uint8_t>> accepted;
  std::uint64_t dropped_too_large = 0;
  {
    Recorder recorder(options, {});
    const std::size_t t =
        recorder.add_topic("aras/a", "m::A", "module m { struct A { long x; }; };", {});
    for (std::uint32_t i = 0; i < 3000; ++i) {
      std::vector<std::uint8_t> payload((i * 977) % 3000);  // 0 B to 2999 B, well mixed
      for (std::size_t b = 0; b < payload.size(); ++b)
        payload[b] = static_cast<std::uint8_t>(i * 31 + b);
      // Refused while the room is full: again once the file thread has written some, so that
      // every size goes through, however fast this machine writes.
      for (int tries = 0; tries < 10000; ++tries) {
        if (recorder.push(t, i, i, i, payload.data(), payload.size())) {
          accepted.push_back(payload);
          break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    }
    std::vector<std::uint8_t> too_large(4097, 7);
    dropped_too_large =
        recorder.push(t, 9999, 9999, 9999, too_large.data(), too_large.size()) ? 0 : 1;
    recorder.close();
    EXPECT_EQ(recorder.counts().written, accepted.size());
  }
  EXPECT_EQ(dropped_too_large, 1u) << "4097 B cannot fit in 4096 B of room";
  EXPECT_EQ(accepted.size(), 3000u);
  mcap::FileReadable in(options.output);
  mcap::ReadHandlers handlers;
  std::size_t n = 0, wrong = 0;
  handlers.message = [&](const mcap::MessageRecord& m) {
    if (n >= accepted.size() || m.size != accepted[n].size() ||
        !std::equal(accepted[n].begin(), accepted[n].end(), m.data))
      ++wrong;
    ++n;
  };
  EXPECT_TRUE(mcap::read_records(in, handlers).complete);
  EXPECT_EQ(n, accepted.size());
  EXPECT_EQ(wrong, 0u) << "a payload changed in the queue";
}

TEST(Recorder, RotatesBySizeEachFileCompleteWithItsSchemasAndChannels) {
  RecorderOptions options;
  options.output = temp_path("rotated.mcap");
  options.rotate_size = 64 * 1024;
  options.chunk_size = 16 * 1024;
  options.compression = mcap::Compression::kNone;
  Recorder recorder(options, {});
  const std::size_t a =
      recorder.add_topic("aras/a", "m::A", "module m { struct A { long x; }; };", {});
  const std::size_t b =
      recorder.add_topic("aras/b", "m::A", "module m { struct A { long x; }; };", {});
  std::vector<std::uint8_t> payload(500, 2);
  for (std::uint32_t i = 0; i < 1000; ++i) {
    while (!recorder.push(i % 2 ? b : a, i, i * 1'000'000ull, 0, payload.data(), payload.size())) {
    }
  }
  recorder.close();
  const RecorderCounts c = recorder.counts();
  EXPECT_GE(c.files, 7u) << "1000 x 0.5 kB in 64 KiB files";
  std::uint64_t total = 0;
  for (std::uint32_t f = 0; f < c.files; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "rotated_%03u.mcap", f);
    mcap::FileReadable in(temp_path(name));
    mcap::ReadHandlers handlers;
    int schemas = 0, channels = 0;
    std::uint64_t messages = 0;
    handlers.schema = [&](const mcap::SchemaRecord&) { ++schemas; };
    handlers.channel = [&](const mcap::ChannelRecord&) { ++channels; };
    handlers.message = [&](const mcap::MessageRecord&) { ++messages; };
    const mcap::ReadResult r = mcap::read_records(in, handlers);
    EXPECT_TRUE(r.complete) << name << ": " << r.error;
    EXPECT_EQ(schemas, 1) << "one schema per type, in every file";
    EXPECT_EQ(channels, 2);
    total += messages;
  }
  EXPECT_EQ(total, 1000u);
}

TEST(RecorderOptions, TheShippedFileLoadsAndMistakesNameTheKey) {
  const auto shipped = runtime::ConfigNode::load_file(ARAS_CONFIG_DIR "/record/record.yaml");
  shipped.skip("node");
  const RecorderOptions o = load_recorder_options(shipped);
  shipped.finish();
  EXPECT_EQ(o.topics, (std::vector<std::string>{"aras/*"}));
  EXPECT_EQ(o.compression, mcap::Compression::kZstd);
  EXPECT_DOUBLE_EQ(o.chunk_duration, 1.0);
  const auto bad = runtime::ConfigNode::from_string("record: {compression: gzip}", "bad.yaml");
  try {
    load_recorder_options(bad);
    FAIL() << "gzip accepted";
  } catch (const runtime::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("record.compression"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aras::record
