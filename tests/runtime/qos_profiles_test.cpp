// The shipped default profile file against the bus table: every topic has a writer and a reader
// profile of its QoS class, and the participant can only talk over loopback.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "aras/runtime/bus.hpp"
#include "aras/runtime/node.hpp"

namespace aras::runtime {
namespace {

namespace dds = eprosima::fastdds::dds;

double seconds(const eprosima::fastrtps::Duration_t& d) { return d.seconds + d.nanosec * 1e-9; }

class QosProfiles : public ::testing::Test {
 protected:
  void SetUp() override {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    ASSERT_EQ(factory->load_XML_profiles_file(ARAS_PROFILES_FILE), ReturnCode_t::RETCODE_OK);
    ASSERT_EQ(factory->load_XML_profiles_file(ARAS_TOPIC_PROFILES_FILE), ReturnCode_t::RETCODE_OK);
  }
};

TEST_F(QosProfiles, EveryBusTopicHasWriterAndReaderProfilesOfItsClass) {
  NodeOptions options;
  options.component = "qos_test";
  options.dds_profiles_file = ARAS_PROFILES_FILE;
  options.dds_topic_profiles_file = ARAS_TOPIC_PROFILES_FILE;
  dds::DomainParticipant* participant = create_participant(options);
  ASSERT_NE(participant, nullptr);
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::Subscriber* subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);

  for (const TopicInfo& topic : bus::kTopics) {
    SCOPED_TRACE(std::string(topic.name));
    dds::DataWriterQos writer;
    dds::DataReaderQos reader;
    ASSERT_EQ(publisher->get_datawriter_qos_from_profile(std::string(topic.name), writer),
              ReturnCode_t::RETCODE_OK);
    ASSERT_EQ(subscriber->get_datareader_qos_from_profile(std::string(topic.name), reader),
              ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(writer.history().kind, dds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(writer.history().depth, 1);
    EXPECT_EQ(reader.history().depth, 1);
    // A killed writer must be noticed in well under a second.
    EXPECT_EQ(writer.liveliness().kind, dds::AUTOMATIC_LIVELINESS_QOS);
    EXPECT_LE(seconds(writer.liveliness().lease_duration), 0.5);
    EXPECT_LE(seconds(writer.liveliness().lease_duration),
              seconds(reader.liveliness().lease_duration));

    // The generated profiles carry the table's deadline, and a periodic topic's deadline gives
    // its reader 2-3 periods.
    if (topic.deadline > 0.0) {
      EXPECT_NEAR(seconds(reader.deadline().period), topic.deadline, 1e-9);
    } else {
      EXPECT_EQ(reader.deadline().period, eprosima::fastrtps::c_TimeInfinite);
    }
    const double period = topic.rate_hz > 0.0 ? 1.0 / topic.rate_hz : 0.0;
    switch (topic.qos) {
      case QosClass::kPeriodic:
        EXPECT_EQ(writer.reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
        EXPECT_EQ(reader.reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
        EXPECT_GE(seconds(reader.deadline().period), 2.0 * period - 1e-9);
        EXPECT_LE(seconds(reader.deadline().period), 3.0 * period + 1e-9);
        break;
      case QosClass::kEvent:
        EXPECT_EQ(writer.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
        EXPECT_EQ(reader.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
        if (topic.deadline > 0.0) {
          EXPECT_LE(topic.deadline, 3.0 * period + 1e-9);
        }
        break;
      case QosClass::kHealth:
        EXPECT_EQ(writer.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
        EXPECT_EQ(writer.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
        EXPECT_EQ(reader.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
        break;
    }
    // The writer offers at least what the reader requests, or they would never match.
    EXPECT_LE(seconds(writer.deadline().period), seconds(reader.deadline().period));
  }
  participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

TEST_F(QosProfiles, DefaultParticipantIsLoopbackOnly) {
  dds::DomainParticipantQos qos;
  ASSERT_EQ(dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "aras_participant", qos),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  // UDPv4 only: over shared memory a restarted node is heard seconds late (aras_profiles.xml).
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      qos.transport().user_transports.front());
  ASSERT_TRUE(udp) << "the default profile's transport is not UDPv4";
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  for (const auto& locator : builtin.metatrafficUnicastLocatorList) {
    EXPECT_TRUE(eprosima::fastrtps::rtps::IPLocator::isLocal(locator));
  }
  for (const auto& locator : builtin.initialPeersList) {
    EXPECT_TRUE(eprosima::fastrtps::rtps::IPLocator::isLocal(locator));
  }
  EXPECT_LT(seconds(builtin.discovery_config.leaseDuration), 1.0);
}

TEST_F(QosProfiles, VehicleParticipantProfileParsesAndIsNotLoopback) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(ARAS_VEHICLE_PROFILES_FILE), ReturnCode_t::RETCODE_OK);
  dds::DomainParticipantQos qos;
  ASSERT_EQ(factory->get_participant_qos_from_profile("aras_vehicle_participant", qos),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_FALSE(qos.wire_protocol().builtin.initialPeersList.empty());
}

TEST_F(QosProfiles, MissingProfileFileIsAClearError) {
  NodeOptions options;
  options.component = "qos_test";
  options.dds_profiles_file = "/nonexistent/profiles.xml";
  options.dds_topic_profiles_file = ARAS_TOPIC_PROFILES_FILE;
  try {
    create_participant(options);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/profiles.xml: cannot open: No such file or directory (Fast DDS XML "
                 "profiles)");
  }
}

}  // namespace
}  // namespace aras::runtime
