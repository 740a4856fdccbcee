# The ARAS chain on the vehicle: the gateway on the vehicle's CAN bus, fusion, the digital road,
# the curve warning, the speed alert and the frontal collision warning, and the HMI manager, each
# on the wall clock; the recorder is installed but not started unless enabled. On the vehicle
# this file is not run: `aras-launch vehicle.yaml --systemd DIR` makes one systemd service of
# each process (deploy/systemd/), ordered by `after`, and the build installs those. On a bench
# with a CAN interface it runs as it is: `aras-launch config/launch/vehicle.yaml --set can=vcan0`.
# `nice` and `cpu_weight` give the safety path (gateway to the curve warning and the HMI) the CPU
# first under load; `config` is where the binaries find their configuration once installed.
variables:
  config: /etc/aras
  can: can0                                   # the vehicle's SocketCAN interface
  map: ${config}/maps/demo_curves.xodr        # the digital road's OpenDRIVE map
  recording: /var/lib/aras/recordings/ride.mcap
  dds_security: ""                            # DDS-Security: a directory deploy/dds-security made

environment:
  ARAS_CLOCK: wall
  ARAS_DDS_PROFILES: ${config}/dds/aras_profiles.xml      # the participant (one ECU: loopback)
  ARAS_DDS_TOPIC_PROFILES: ${config}/dds/aras_topics.xml  # the topics' QoS
  ARAS_DDS_SECURITY: ${dds_security}                      # "": none

stop_timeout: 5.0

processes:
  gateway:
    command: aras-gateway
    args: [--can, "socketcan:${can}"]
    nice: -10
    cpu_weight: 400
  fusion:
    command: aras-fusion
    args: [--set, "map=${map}"]
    nice: -10
    cpu_weight: 400
  road:
    command: aras-road-node
    args: [--set, "map=${map}"]
    nice: -5
    cpu_weight: 200
  cw:
    command: aras-cw
    after: [road]
    nice: -5
    cpu_weight: 400
  speed_alert:
    command: aras-speed-alert
    after: [road]
    cpu_weight: 200
  fcw:
    command: aras-fcw
    after: [road]
    nice: -5
    cpu_weight: 400
  hmi:
    command: aras-hmi
    after: [cw, speed_alert, fcw]
    nice: -10
    cpu_weight: 400
  record:
    command: aras-record
    args: [--output, "${recording}"]
    after: [hmi]
    cpu_weight: 50
    enabled: false
    state_directory: aras/recordings
