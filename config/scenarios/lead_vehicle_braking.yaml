# A lead vehicle 60 m ahead at the rider's 22 m/s brakes hard (6 m/s^2) to a stop at 8 s; the
# reactive rider brakes hard (riders/reactive_hard.yaml, 6.5 m/s^2) one reaction time after the
# frontal collision warning reaches it. Without a warning it reaches the lead vehicle (the summary
# says so).
road: ../maps/speed_limit_drop.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 22.0}
rider: riders/reactive_hard.yaml
friction: 1.0
seed: 5
lead: {gap: 60.0, speed: 22.0, brake_at: 8.0, braking: 6.0, brake_to: 0.0}
end: {distance: 700}
