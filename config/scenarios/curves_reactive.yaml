# The reactive rider on the curvy road (config/maps/curves.xodr) from 25 m/s, with its HMI on: it
# brakes one reaction time after each warning the HMI shows. Paired with
# curves_reactive_baseline.yaml, the same ride with the HMI off, as the paper's Fig. 10 compares.
road: ../maps/curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 25.0}
rider: riders/reactive.yaml
hmi: true
friction: 1.0
seed: 11
end: {end_of_road: true}
