#include "health_watch.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <stdexcept>

#include "aras/bus/topics.hpp"
#include "aras/msg/healthPubSubTypes.h"
#include "aras/runtime/config.hpp"
#include "aras/runtime/health.hpp"
#include "aras/runtime/participant.hpp"

namespace aras::launch {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

struct HealthWatch::Dds : dds::DataReaderListener {
  HealthWatch* owner = nullptr;
  dds::DomainParticipant* participant = nullptr;
  dds::DataReader* reader = nullptr;

  void on_data_available(dds::DataReader* r) override {
    msg::Health sample;
    dds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      // The IDL's order is the runtime's (aras/runtime/health.hpp).
      const auto state = static_cast<runtime::HealthState>(sample.state());
      owner->on_sample(sample.component_name(), std::string(runtime::to_string(state)),
                       sample.reason());
    }
  }
};

HealthWatch::HealthWatch() : dds_(std::make_unique<Dds>()) {
  event_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (event_fd_ < 0) throw std::runtime_error("health watch: eventfd failed");
  dds_->owner = this;
  runtime::NodeOptions options =
      runtime::load_node_options(runtime::ConfigNode::from_string("", "(defaults)"), "launch");
  dds_->participant = runtime::create_participant(options);
  dds::TypeSupport type(new msg::HealthPubSubType());
  type.register_type(dds_->participant);
  const std::string name(bus::kHealth.name());
  dds::Topic* topic =
      dds_->participant->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Subscriber* subscriber = dds_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos qos;
  if (topic == nullptr || subscriber == nullptr ||
      subscriber->get_datareader_qos_from_profile(name, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("health watch: cannot read " + name);
  }
  // No deadline: liveliness is judged from the samples' ages, and a reader requesting none
  // matches every writer, whatever deadline it offers.
  qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  dds_->reader = subscriber->create_datareader(topic, qos, dds_.get());
  if (dds_->reader == nullptr) throw std::runtime_error("health watch: no reader of " + name);
}

HealthWatch::~HealthWatch() {
  aras::runtime::delete_participant(dds_->participant);
  if (event_fd_ >= 0) close(event_fd_);
}

void HealthWatch::drain() const {
  std::uint64_t count = 0;
  while (read(event_fd_, &count, sizeof count) == sizeof count) {
  }
}

std::string HealthWatch::state(const std::string& component, std::string* reason) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = latest_.find(component);
  if (it == latest_.end()) return "";
  if (reason != nullptr) *reason = it->second.second;
  return it->second.first;
}

void HealthWatch::on_sample(const std::string& component, const std::string& state,
                            const std::string& reason) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    latest_[component] = {state, reason};
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = write(event_fd_, &one, sizeof one);
}

}  // namespace aras::launch
