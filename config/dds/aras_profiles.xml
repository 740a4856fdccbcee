<?xml version="1.0" encoding="UTF-8"?>
<!--
  ARAS bus QoS, default profile: LOOPBACK ONLY. UDPv4 restricted to 127.0.0.1; discovery is
  unicast to 127.0.0.1 (no multicast), so no DDS traffic leaves the host. Multi-ECU vehicle
  networks use config/dds/vehicle_participant.xml.

  No shared-memory transport, deliberately. Fast DDS 2.9 gives a restarted process the dead
  one's participant id, and so its shared-memory port; the writers that stayed alive go on
  pushing into the dead port until a health check of up to 1 s each finds nobody reads it. A
  reader SIGKILLed and restarted 0.5 s later (systemd's RestartSec) heard its writer 1.5-3.5 s
  after its start, most of the 2 s the chain has to recover or more; over UDP 0.04-0.22 s. At
  the bus's rates loopback UDP costs nothing measurable: the same hop, in back-to-back runs of
  tests/deploy/dds_security_benchmark.py, p50 0.46-0.48 ms with shared memory, 0.48 ms without.

  This file holds the participant and its transports only. The topics' QoS (one data_writer and
  one data_reader profile per topic, named after it) are generated from idl/bus.yaml into
  aras_topics.xml, which the nodes load beside this one. The participant lease is 500 ms, so a
  killed process is noticed by its readers in well under a second.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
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
  </profiles>
</dds>
