# The whole ARAS chain, each process on its own, as on the vehicle: the ride simulator and the
# gateway meet on a udp-multicast CAN bus; fusion, the digital road, the curve warning, the speed
# alert, the frontal collision warning and the HMI manager on the DDS bus; the HMI's commands go
# back through the gateway to the simulated rider. deploy/aras demo runs it with aras-launch;
# variables are set with `aras-launch config/launch/demo.yaml --set NAME=VALUE`.
variables:
  scenario: ${launch_dir}/../scenarios/demo.yaml
  map: ${launch_dir}/../maps/demo_curves.xodr  # the scenario's road, for fusion and the road node
  rider: ""                                     # a rider file in place of the scenario's; "": its own
  hmi_setup: effective                          # acceptance | effective | off
  node_clock: lockstep                          # lockstep | sim
  sim_clock: lockstep                           # lockstep | fast | real (with node_clock sim)
  duration: "0"                                 # simulated seconds at most, 0: the whole ride
  can: udp-multicast://239.74.163.20:43200
  truth: /dev/null                              # the simulator's truth as CSV
  recording: ride.mcap                          # the recorder's MCAP file
  vehicle: "sport-tourer with rider (config/cw/cw.yaml vehicle, config/ridesim/plant.yaml)"
  rider_profile: "normal (config/cw/cw.yaml rider_profile)"
  dds_security: ""                              # DDS-Security: a directory deploy/dds-security made
  cw_config: ${launch_dir}/../cw/cw.yaml        # the curve warning's file (planner, solver, warning)

environment:
  ARAS_CLOCK: ${node_clock}
  ARAS_DDS_SECURITY: ${dds_security}  # "": none

processes:
  gateway:
    command: aras-gateway
    args: [--can, "${can}", --set, "frames.publish=true"]  # the frames, for the recording
  fusion:
    command: aras-fusion
    args: [--set, "map=${map}"]
  road:
    command: aras-road-node
    args: [--set, "map=${map}"]
  cw:
    command: aras-cw
    args: [--config, "${cw_config}"]
  speed_alert:
    command: aras-speed-alert
  fcw:
    command: aras-fcw
  hmi:
    command: aras-hmi
    args: [--set, "setup=${hmi_setup}"]
  record:                   # every aras/ topic into MCAP (opens in Foxglove)
    command: aras-record
    args: [--output, "${recording}", --meta, "scenario=${scenario}", --meta, "hmi_setup=${hmi_setup}",
           --meta, "rider=${rider}", --meta, "vehicle=${vehicle}",
           --meta, "rider_profile=${rider_profile}"]
  monitor:                  # the timeline on the launcher's stdout, the summary at the end
    command: aras-monitor
    output: inherit
  ridesim:
    command: aras-ridesim
    args: [--scenario, "${scenario}", --rider, "${rider}", --clock, "${sim_clock}", --can, "${can}",
           --duration, "${duration}", --truth, "${truth}",
           --participants, "gateway,fusion,road,cw,speed_alert,fcw,hmi,record,monitor"]
    main: true
