// A node's DDS participant and the options that choose it: XML profiles, domain, clock mode.
// Nodes get theirs through Node; tools that are not nodes (aras-topic) call create_participant().
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>

#include "aras/runtime/clock.hpp"
#include "aras/runtime/config.hpp"

namespace aras::runtime {

// A node that cannot start (profiles, entities): one line for the user, exit non-zero.
class NodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeOptions {
  std::string component;          // health key and Header::source, e.g. "cw" [-]
  std::string dds_profiles_file;  // Fast DDS XML: the default participant and transports [path]
  // Fast DDS XML: one writer and one reader profile per topic, generated from idl/bus.yaml [path]
  std::string dds_topic_profiles_file;
  // Optional second XML file loaded after the first, holding the participant profile of a real
  // ECU network (config/dds/vehicle_participant.xml); empty = none [path].
  std::string participant_profiles_file;
  std::string participant_profile = "aras_participant";  // participant profile to use [-]
  // DDS-Security (security.hpp): the directory deploy/dds-security made, "" = none [path], and
  // the identity in it this participant uses, "" = the component's name [-].
  std::string dds_security;
  std::string dds_identity;
  std::uint32_t domain_id = 0;   // DDS domain [-], 0..232
  double health_period = 1.0;    // aras/health publication period when nothing changes [s]
  double startup_timeout = 2.0;  // an input with no sample this long after start is stale [s]
  // Where time comes from: wall, or aras/clock (sim), or aras/clock in lockstep [-].
  ClockMode clock = ClockMode::kWall;
  // Lockstep: wall time to wait for a step's inputs, or for the owner's next step, before the
  // node names what it waits for on stderr [s].
  double lockstep_timeout = 10.0;
};

// Reads the optional `node:` section of a component's YAML (keys dds_profiles,
// dds_topic_profiles, dds_participant_profiles, dds_participant_profile, domain_id,
// health_period, startup_timeout, clock, lockstep_timeout). The environment overrides the DDS
// choices (ARAS_DDS_PROFILES, ARAS_DDS_TOPIC_PROFILES, ARAS_DDS_PARTICIPANT_PROFILES,
// ARAS_DDS_PARTICIPANT_PROFILE, ARAS_DOMAIN_ID, ARAS_CLOCK) so that tests and each ECU's systemd
// units can pick them per process; ARAS_DDS_SECURITY and ARAS_DDS_IDENTITY turn DDS-Security on.
NodeOptions load_node_options(const ConfigNode& config, const std::string& component);

// The DDS-Security identity a participant with these options authenticates with: dds_identity,
// else the component's name [-].
std::string security_identity(const NodeOptions& options);

// The profile files used when neither config nor environment names them: config/dds/ of the
// installation, else of the source tree (participant) and build tree (topics) of this binary.
std::string default_dds_profiles_file();
std::string default_dds_topic_profiles_file();

// Loads the XML profiles and creates a participant named "aras/<component>" from the participant
// profile. Nodes call it through Node; tools that are not nodes (aras-topic) call it directly.
eprosima::fastdds::dds::DomainParticipant* create_participant(
    const NodeOptions& options,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

// Deletes `participant`'s entities, then the participant, and sets it to null (null: nothing to
// do). Entities first, and the participant before the listeners it was given: its threads call
// them until it is gone. Every owner of a participant ends it so, a constructor that throws too.
void delete_participant(eprosima::fastdds::dds::DomainParticipant*& participant);

// Every type the runtime registers goes without its TypeObject and TypeInformation in discovery:
// they crash other Fast DDS 2.9 participants that have not registered our types (see node.cpp).
void without_type_objects(eprosima::fastdds::dds::TypeSupport& support);

// Lockstep readers and writers keep what a step produces until the step that consumes it: a
// peer may publish several samples of one topic while this node is still busy. The recorder's
// readers, and aras-topic's, keep as many, so that a loaded machine delays what they take but
// loses none of it (with the profiles' keep-last-1 and a core busy the recorder lost 28 clock
// ticks in a row, and `aras-topic echo` warnings of a lockstep ride).
constexpr std::int32_t kDeepHistoryDepth = 64;

// A reader that takes every sample late rather than the last one only: a keep-last history of
// at least kDeepHistoryDepth samples per instance.
void keep_every_sample(eprosima::fastdds::dds::DataReaderQos& qos);

// A keyed topic holds one instance per component or function. Fast DDS's default room, 10
// instances, is the demo's process count exactly: the samples of an 11th writer would be refused
// ("History has reached the maximum number of instances") and, in lockstep, stall the run.
constexpr std::int32_t kMaxInstances = 64;

// Room in a keyed topic's reader for kMaxInstances instances of its history each.
void make_room_for_instances(eprosima::fastdds::dds::DataReaderQos& qos);

}  // namespace aras::runtime
