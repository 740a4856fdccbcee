# A curvy real road (config/maps/curves.xodr: esmini's curves.xodr with a geoReference), 1.15 km
# of S-bends down to a 98 m radius, with the late braker rider from 30 m/s.
road: ../maps/curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 30.0}
rider: riders/late_braker.yaml
friction: 1.0
seed: 11
end: {end_of_road: true}
