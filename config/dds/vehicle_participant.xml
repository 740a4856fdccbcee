<?xml version="1.0" encoding="UTF-8"?>
<!--
  Participant profile for a vehicle with several ECUs on an automotive Ethernet network. Loaded
  after aras_profiles.xml and aras_topics.xml (the topics' QoS) by setting, in each systemd unit:
    ARAS_DDS_PARTICIPANT_PROFILES=/etc/aras/dds/vehicle_participant.xml
    ARAS_DDS_PARTICIPANT_PROFILE=aras_vehicle_participant
  EDIT BEFORE USE: the addresses below are RFC 5737 documentation placeholders. Put this ECU's
  address in the whitelist and the unicast locator, and every ARAS ECU in initialPeersList.
  Discovery stays unicast (no multicast on the vehicle network). Processes on the same ECU talk
  over UDP too: with shared memory a restarted process is heard seconds late (aras_profiles.xml
  says why).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>aras_vehicle_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>192.0.2.10</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="aras_vehicle_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>aras_vehicle_udp</transport_id>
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
            <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
            <locator><udpv4><address>192.0.2.11</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
