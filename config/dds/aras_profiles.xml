<?xml version="1.0" encoding="UTF-8"?>
<!--
  ARAS bus QoS, default profile: LOOPBACK ONLY. Shared memory between processes of one host plus
  UDPv4 restricted to 127.0.0.1; discovery is unicast to 127.0.0.1 (no multicast), so no DDS
  traffic leaves the host. Multi-ECU vehicle networks use config/dds/vehicle_profiles.xml.

  One data_writer and one data_reader profile per bus topic, named after the topic; the node
  runtime creates every entity with the profile of its topic. QoS classes:
    periodic  sensor and state streams: BEST_EFFORT, KEEP_LAST 1, deadline 2-3 periods
    event     plans, warnings, HMI commands: RELIABLE, KEEP_LAST 1, deadline 3 periods
    health    aras/health: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per component
  Liveliness is AUTOMATIC with a 250 ms lease and the participant lease is 500 ms, so a killed
  process is noticed by its readers in well under a second.
  components/runtime/include/aras/runtime/bus.hpp lists the same topics; a test keeps them equal.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>aras_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>aras_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- unicast discovery probes participant ids 0..31 on 127.0.0.1: room for every node -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="aras_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>aras_shm</transport_id>
          <transport_id>aras_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>0</sec><nanosec>500000000</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>100000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period><sec>0</sec><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- aras/sensor/imu: periodic, 100 Hz, from gateway -->
    <data_writer profile_name="aras/sensor/imu">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>25000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/sensor/imu">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>25000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/sensor/gnss: periodic, 10 Hz, from gateway -->
    <data_writer profile_name="aras/sensor/gnss">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/sensor/gnss">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/sensor/vehicle: periodic, 50 Hz, from gateway -->
    <data_writer profile_name="aras/sensor/vehicle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/sensor/vehicle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/sensor/radar: periodic, 20 Hz, from gateway -->
    <data_writer profile_name="aras/sensor/radar">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>125000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/sensor/radar">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>125000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/state/vehicle: periodic, 100 Hz, from fusion -->
    <data_writer profile_name="aras/state/vehicle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>25000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/state/vehicle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>25000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/road/ahead: periodic, 10 Hz, from road -->
    <data_writer profile_name="aras/road/ahead">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/road/ahead">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/cw/preview: event, 10 Hz, from cw -->
    <data_writer profile_name="aras/cw/preview">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/cw/preview">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/warning: event, 10 Hz, from cw, speed alert, fcw -->
    <data_writer profile_name="aras/warning">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/warning">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/hmi/command: event, 10 Hz, from hmi -->
    <data_writer profile_name="aras/hmi/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/hmi/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>300000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- aras/health: health, 1 Hz, from every node -->
    <data_writer profile_name="aras/health">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>

    <data_reader profile_name="aras/health">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>
