#include "aras/record/recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace aras::record {

RecorderOptions load_recorder_options(const runtime::ConfigNode& config) {
  RecorderOptions o;
  const runtime::ConfigNode r = config.child("record");
  if (r.has("topics")) o.topics = r.texts("topics");
  if (o.topics.empty()) throw runtime::ConfigError(r.where("topics") + ": none");
  o.output = r.text_or("output", o.output);
  const std::string compression = r.choice("compression", {"none", "zstd", "lz4"});
  mcap::parse_compression(compression == "none" ? "" : compression, o.compression);
  o.compression_level = static_cast<int>(
      r.integer_or("compression_level", 0, 0, o.compression == mcap::Compression::kLz4 ? 12 : 19));
  o.chunk_size = static_cast<std::size_t>(r.integer_or("chunk_size", 1 << 20, 1024, 64 << 20));
  o.chunk_duration = r.number_or("chunk_duration", o.chunk_duration, 0.01, 60.0);
  o.queue_capacity = static_cast<std::size_t>(r.integer_or("queue_capacity", 4096, 16, 1'000'000));
  o.sample_reserve = static_cast<std::size_t>(r.integer_or("sample_reserve", 1024, 64, 1 << 20));
  o.rotate_size = static_cast<std::uint64_t>(r.integer_or("rotate_size", 0, 0, 1LL << 42));
  o.rotate_duration = r.number_or("rotate_duration", 0.0, 0.0, 1e6);
  return o;
}

Recorder::Recorder(RecorderOptions options, std::map<std::string, std::string> metadata)
    : options_(std::move(options)), metadata_(std::move(metadata)) {
  ring_.resize(options_.queue_capacity);
  payloads_.resize(std::max<std::size_t>(options_.queue_capacity * options_.sample_reserve, 1));
  open_file(0);
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() { close(); }

std::string Recorder::file_name(std::uint32_t index) const {
  if (options_.rotate_size == 0 && options_.rotate_duration <= 0.0) return options_.output;
  std::string base = options_.output;
  if (base.size() > 5 && base.compare(base.size() - 5, 5, ".mcap") == 0)
    base.resize(base.size() - 5);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%03u.mcap", index);
  return base + suffix;
}

void Recorder::open_file(std::uint64_t log_time) {
  const std::string name = file_name(counts_.files);
  mcap::WriterOptions w;
  w.library = "aras-record";
  w.compression = options_.compression;
  w.compression_level = options_.compression_level;
  w.chunk_size = options_.chunk_size;
  w.chunk_duration = static_cast<std::uint64_t>(options_.chunk_duration * 1e9);
  auto file = std::make_unique<mcap::FileWritable>(name);
  auto writer = std::make_unique<mcap::Writer>(*file, w);
  writer->add_metadata("ride", metadata_);
  std::map<std::string, std::uint16_t> schemas;
  schema_ids_.clear();
  channels_.clear();
  for (const Topic& t : topics_) {
    auto [it, added] = schemas.emplace(t.type_name, 0);
    if (added) it->second = writer->add_schema(t.type_name, "omgidl", t.schema);
    schema_ids_.push_back(it->second);
    channels_.push_back(writer->add_channel(it->second, t.name, "cdr", t.info));
  }
  writer->flush();
  const std::lock_guard<std::mutex> lock(mutex_);
  file_ = std::move(file);
  writer_ = std::move(writer);
  file_start_ = log_time;
  ++counts_.files;
  counts_.file = name;
}

void Recorder::close_file() {
  if (!writer_) return;
  writer_->close();
  const std::lock_guard<std::mutex> lock(mutex_);
  counts_.bytes = file_->size();
  writer_.reset();
  file_.reset();
}

std::size_t Recorder::add_topic(const std::string& topic, const std::string& type_name,
                                const std::string& schema,
                                const std::map<std::string, std::string>& info) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (counts_.written > 0 || count_ > 0 || counts_.dropped > 0)
    throw std::logic_error("recorder: topic " + topic + " added after the first sample");
  if (!writer_) throw std::logic_error("recorder: topic " + topic + " added after close()");
  topics_.push_back({topic, type_name, schema, info});
  // No sample yet: the file thread does not touch the writer until one is queued.
  std::uint16_t schema_id = 0;
  for (std::size_t i = 0; i + 1 < topics_.size() && schema_id == 0; ++i)
    if (topics_[i].type_name == type_name) schema_id = schema_ids_[i];
  if (schema_id == 0) schema_id = writer_->add_schema(type_name, "omgidl", schema);
  schema_ids_.push_back(schema_id);
  channels_.push_back(writer_->add_channel(schema_id, topic, "cdr", info));
  return topics_.size() - 1;
}

bool Recorder::push(std::size_t topic, std::uint32_t sequence, std::uint64_t log_time,
                    std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::uint64_t room = payloads_.size();
    if (count_ == 0) read_ = write_ = 0;  // empty: a whole lap for it, none lost to skipping
    std::uint64_t start = write_;
    if (start % room + size > room) start += room - start % room;  // from the beginning
    if (stopping_ || !error_.empty() || count_ == ring_.size() || topic >= topics_.size() ||
        size > room || start + size - read_ > room) {
      ++counts_.dropped;
      return false;
    }
    Slot& s = ring_[(head_ + count_) % ring_.size()];
    s.topic = topic;
    s.sequence = sequence;
    s.log_time = log_time;
    s.publish_time = publish_time;
    s.start = start;
    s.size = size;
    if (size > 0) std::memcpy(payloads_.data() + start % room, data, size);
    write_ = start + size;
    ++count_;
  }
  wake_.notify_one();
  return true;
}

void Recorder::run() {
  while (true) {
    std::size_t at = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return count_ > 0 || stopping_; });
      if (count_ == 0) return;  // stopping, everything written
      at = head_;
    }
    // push() writes only behind head_ + count_ and outside [read_, write_): this one is ours.
    const Slot& s = ring_[at];
    try {
      if (counts_.written == 0 && counts_.files == 1) file_start_ = s.log_time;
      const bool rotate =
          (options_.rotate_size > 0 && file_->size() >= options_.rotate_size) ||
          (options_.rotate_duration > 0.0 &&
           s.log_time >= file_start_ + static_cast<std::uint64_t>(options_.rotate_duration * 1e9));
      if (rotate) {
        close_file();
        open_file(s.log_time);
      }
      writer_->write(channels_[s.topic], s.sequence, s.log_time, s.publish_time,
                     payloads_.data() + s.start % payloads_.size(), s.size);
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(mutex_);
      error_ = counts_.file + ": " + e.what();
      counts_.dropped += count_;
      count_ = 0;
      read_ = write_;
      return;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    read_ = s.start + s.size;
    head_ = (head_ + 1) % ring_.size();
    --count_;
    ++counts_.written;
    counts_.bytes = file_->size();
  }
}

void Recorder::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  try {
    close_file();
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = counts_.file + ": " + e.what();
  }
}

RecorderCounts Recorder::counts() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

std::string Recorder::error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace aras::record
