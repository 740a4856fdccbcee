#include "aras/runtime/serialized.hpp"

#include <cstring>
#include <memory>

#include "aras/runtime/node.hpp"

namespace aras::runtime {

namespace rtps = eprosima::fastrtps::rtps;
namespace dds = eprosima::fastdds::dds;

namespace {

// The payload as a SerializedPayload_t the generated types can decode.
bool decode_header(const BusType& type, const std::vector<std::uint8_t>& bytes, SampleHeader& out) {
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.header_of(payload, out);
}

}  // namespace

SerializedPubSubType::SerializedPubSubType(const BusType& type)
    : type_(type), typed_(type.make()), scratch_(typed_->createData()) {
  setName(typed_->getName());
  m_typeSize = typed_->m_typeSize;
  m_isGetKeyDefined = typed_->m_isGetKeyDefined;
}

SerializedPubSubType::~SerializedPubSubType() {
  typed_->deleteData(scratch_);
  delete typed_;
}

bool SerializedPubSubType::serialize(void* data, rtps::SerializedPayload_t* payload) {
  const auto& sample = *static_cast<const SerializedSample*>(data);
  const auto size = static_cast<std::uint32_t>(sample.payload.size());
  if (size < 4 || size > payload->max_size) return false;
  std::memcpy(payload->data, sample.payload.data(), size);
  payload->length = size;
  // Encapsulation identifier 0x0001 is CDR little endian, 0x0000 big endian.
  payload->encapsulation = sample.payload[1] == 1 ? CDR_LE : CDR_BE;
  return true;
}

bool SerializedPubSubType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto& sample = *static_cast<SerializedSample*>(data);
  sample.payload.assign(payload->data, payload->data + payload->length);
  sample.header = SampleHeader{};
  return payload->length >= 4 && decode_header(type_, sample.payload, sample.header);
}

std::function<uint32_t()> SerializedPubSubType::getSerializedSizeProvider(void* data) {
  return [data] {
    return static_cast<uint32_t>(static_cast<const SerializedSample*>(data)->payload.size());
  };
}

void* SerializedPubSubType::createData() { return new SerializedSample(); }

void SerializedPubSubType::deleteData(void* data) { delete static_cast<SerializedSample*>(data); }

bool SerializedPubSubType::getKey(void* data, rtps::InstanceHandle_t* handle, bool force_md5) {
  if (!m_isGetKeyDefined) return false;
  const auto& sample = *static_cast<const SerializedSample*>(data);
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(sample.payload.size()));
  std::memcpy(payload.data, sample.payload.data(), sample.payload.size());
  payload.length = static_cast<std::uint32_t>(sample.payload.size());
  try {
    return typed_->deserialize(&payload, scratch_) && typed_->getKey(scratch_, handle, force_md5);
  } catch (const std::exception&) {
    return false;
  }
}

bool SerializedPublisher::publish(SerializedSample& sample) {
  auto& last = last_[sample.header.source];
  last = std::max(last, sample.header.sequence_number);
  ++sequence_number_;
  return writer_->write(&sample);
}

std::vector<WriterMark> SerializedPublisher::marks() const {
  std::vector<WriterMark> out;
  for (const auto& [source, last] : last_) out.push_back({source, topic_, last});
  return out;
}

SerializedSubscription::SerializedSubscription(std::string topic, const Clock& clock,
                                               double startup_timeout, double deadline,
                                               double window, bool hold, std::function<void()> wake,
                                               Callback on_sample, const BusType* typed)
    : SubscriptionBase(std::move(topic), clock, startup_timeout, deadline, window, hold,
                       std::move(wake)),
      on_sample_(std::move(on_sample)),
      type_(typed) {
  if (type_ != nullptr) {
    typed_ = type_->make();
    typed_sample_ = typed_->createData();
  }
}

SerializedSubscription::~SerializedSubscription() {
  if (typed_ != nullptr) {
    typed_->deleteData(typed_sample_);
    delete typed_;
  }
}

bool SerializedSubscription::take_typed(eprosima::fastdds::dds::SampleInfo& info) {
  if (reader_->take_next_sample(typed_sample_, &info) != ReturnCode_t::RETCODE_OK) return false;
  if (!info.valid_data) return true;
  const std::uint32_t size = typed_->getSerializedSizeProvider(typed_sample_)();
  if (payload_.max_size < size) payload_.reserve(size);
  payload_.length = 0;
  sample_.header = SampleHeader{};
  if (!typed_->serialize(typed_sample_, &payload_)) {
    info.valid_data = false;
    return true;
  }
  sample_.payload.assign(payload_.data, payload_.data + payload_.length);
  if (!decode_header(*type_, sample_.payload, sample_.header)) info.valid_data = false;
  return true;
}

void SerializedSubscription::deliver(const StepMarks* marks) {
  std::deque<std::pair<SerializedSample, std::string>> later;
  for (auto& [sample, id] : held_) {
    if (marks != nullptr &&
        !marks->published_before(sample.header.source, topic(), sample.header.sequence_number)) {
      later.emplace_back(std::move(sample), std::move(id));
      continue;
    }
    use(sample, id);
  }
  held_.swap(later);
}

void SerializedSubscription::take_samples() {
  eprosima::fastdds::dds::SampleInfo info;
  while (typed_ != nullptr
             ? take_typed(info)
             : reader_->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (hold_) {
      received(sample_.header.source, sample_.header.sequence_number);
      held_.emplace_back(sample_, writer_id(info));
      continue;
    }
    use(sample_, writer_id(info));
  }
}

void SerializedSubscription::use(const SerializedSample& sample, const std::string& id) {
  // Instances are not told apart here (a recorder keeps every sample whatever its key), so
  // neither are their writers.
  (void)id;
  monitor_.on_sample(clock_.now_ns());
  if (on_sample_) on_sample_(sample);
}

namespace {

const BusType& bus_type(std::string_view topic) {
  const BusType* type = find_bus_type(topic);
  if (type == nullptr) throw NodeError(std::string(topic) + ": not a bus topic (idl/bus.yaml)");
  return *type;
}

}  // namespace

SerializedPublisher& Node::advertise_serialized(std::string_view topic) {
  const std::string name(topic);
  auto listener = std::make_unique<WriterListener>();
  auto* writer = create_writer(name, new SerializedPubSubType(bus_type(topic)), listener.get());
  auto publisher = std::make_unique<SerializedPublisher>(writer, std::move(listener),
                                                         options_.component, name, clock_);
  auto& ref = *publisher;
  publishers_.push_back(std::move(publisher));
  return ref;
}

SerializedSubscription& Node::subscribe_serialized(std::string_view topic,
                                                   SerializedSubscription::Callback on_sample,
                                                   InputRole role) {
  const std::string name(topic);
  const BusType& type = bus_type(topic);
  const TopicInfo& info = *find_bus_topic(type.topic);
  const std::unique_ptr<dds::TopicDataType> probe(type.make());
  const dds::TypeSupport registered = participant_->find_type(probe->getName());
  const bool typed =
      !registered.empty() && dynamic_cast<SerializedPubSubType*>(registered.get()) == nullptr;
  auto subscription = std::make_unique<SerializedSubscription>(
      name, clock_, options_.startup_timeout, judged_deadline(info), liveness_window(info),
      clock_.simulated(), [this] { wake(); }, std::move(on_sample), typed ? &type : nullptr);
  auto& ref = *subscription;
  create_reader(name, typed ? type.make() : new SerializedPubSubType(type), subscription.get(),
                true);
  subscriptions_.push_back(std::move(subscription));
  required_.push_back(role == InputRole::kRequired);
  return ref;
}

}  // namespace aras::runtime
