// The recorder's core: samples in (from any thread), MCAP files out, on a thread of its own so
// that compression and disk never hold up the bus. The queue between them is bounded, in samples
// and in bytes, and allocated once; a sample that finds it full is dropped and counted, never
// lost silently. One
// channel per topic (message encoding "cdr": the payload as received), one schema per IDL type;
// rotation to a new file by size or by log time, each file complete in itself.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aras/mcap/writer.hpp"
#include "aras/runtime/config.hpp"

namespace aras::record {

struct RecorderOptions {
  // Topic patterns ('*' any characters, '?' one), e.g. "aras/*", "aras/sensor/*" [-].
  std::vector<std::string> topics{"aras/*"};
  // The first file; with rotation NAME_000.mcap, NAME_001.mcap ... beside it [path].
  std::string output = "ride.mcap";
  mcap::Compression compression = mcap::Compression::kZstd;
  int compression_level = 0;          // zstd 1-19, lz4 0-12, 0 the codec's default [-]
  std::size_t chunk_size = 1 << 20;   // [B] 1 KiB-64 MiB
  double chunk_duration = 1.0;        // a chunk reaches the disk at least this often [s]
  std::size_t queue_capacity = 4096;  // samples between the bus and the file [-]
  // The queue's payload room is queue_capacity x sample_reserve bytes, shared: a larger sample
  // takes more of it, and a sample larger than all of it is dropped [B] 64-1 MiB.
  std::size_t sample_reserve = 1024;
  std::uint64_t rotate_size = 0;  // a new file past this size, 0 never [B]
  double rotate_duration = 0.0;   // a new file past this much log time, 0 never [s]
};

// The `record:` section of config/record/record.yaml (keys as above; paths relative to the file).
RecorderOptions load_recorder_options(const runtime::ConfigNode& config);

struct RecorderCounts {
  std::uint64_t written = 0;  // samples in the files [-]
  std::uint64_t dropped = 0;  // samples that found the queue full [-]
  std::uint64_t bytes = 0;    // of the files so far [B]
  std::uint32_t files = 0;    // [-]
  std::string file;           // the one being written
};

class Recorder {
 public:
  // `metadata`: the "ride" metadata record of every file (scenario, build, vehicle, ...).
  // Throws std::runtime_error when the first file cannot be created.
  Recorder(RecorderOptions options, std::map<std::string, std::string> metadata);
  ~Recorder();  // close()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Before the first sample: a topic, its IDL type and that type's schema text. Returns its id.
  std::size_t add_topic(const std::string& topic, const std::string& type_name,
                        const std::string& schema, const std::map<std::string, std::string>& info);
  // From any thread: false (and counted) when the queue is full. Times [ns].
  bool push(std::size_t topic, std::uint32_t sequence, std::uint64_t log_time,
            std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Writes what is queued, closes the file (summary, footer). Idempotent.
  void close();
  RecorderCounts counts() const;
  // A write error of the file thread ("" while none): the recording stopped there.
  std::string error() const;

 private:
  struct Topic {
    std::string name, type_name, schema;
    std::map<std::string, std::string> info;
  };
  struct Slot {
    std::size_t topic = 0;
    std::uint32_t sequence = 0;
    std::uint64_t log_time = 0, publish_time = 0;
    std::uint64_t start = 0;  // of its payload, a position in the byte stream (see payloads_)
    std::size_t size = 0;     // [B]
  };
  void run();
  void open_file(std::uint64_t log_time);
  void close_file();
  std::string file_name(std::uint32_t index) const;

  RecorderOptions options_;
  std::map<std::string, std::string> metadata_;
  std::vector<Topic> topics_;
  std::vector<Slot> ring_;
  std::size_t head_ = 0, count_ = 0;  // the oldest queued slot, slots queued
  // The payloads, in the order queued: positions grow without end and map to payloads_ modulo
  // its size; [read_, write_) is queued. A payload never wraps: one that does not fit before the
  // end starts at the beginning, and the bytes it skips are freed with it. A slot's bytes are
  // held from its push to its write, so memory stays what the constructor allocated, whatever
  // sizes the samples have.
  std::vector<std::uint8_t> payloads_;
  std::uint64_t read_ = 0, write_ = 0;  // [B]
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  RecorderCounts counts_;
  std::string error_;
  // The file thread's own.
  std::unique_ptr<mcap::FileWritable> file_;
  std::unique_ptr<mcap::Writer> writer_;
  std::vector<std::uint16_t> schema_ids_, channels_;  // per topic, in the open file
  std::uint64_t file_start_ = 0;                      // log time of its first sample [ns]
  std::thread thread_;
};

}  // namespace aras::record
