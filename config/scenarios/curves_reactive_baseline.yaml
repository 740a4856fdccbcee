# The baseline of curves_reactive.yaml: the same rider, road and seed with the HMI off (the
# warnings are still computed and logged, the rider never sees them).
road: ../maps/curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 25.0}
rider: riders/reactive.yaml
hmi: false
friction: 1.0
seed: 11
end: {end_of_road: true}
