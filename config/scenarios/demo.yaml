# The demo's ride (deploy/aras demo): the reactive rider from 25 m/s (90 km/h) with its HMI on,
# on the S-bends of config/maps/demo_curves.xodr (curves.xodr with legal limits): the curve
# warning before the bends it is too fast for, the speed alert before the 50 km/h village at
# 800 m, and the frontal collision warning for a car ahead that slows down for the village.
road: ../maps/demo_curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 25.0}
rider: riders/reactive.yaml
hmi: true
friction: 1.0
seed: 21
lead: {gap: 200.0, speed: 22.0, brake_at: 25.0, braking: 3.0, brake_to: 10.0}
end: {distance: 1120}  # before the road ends, where the car ahead parks
