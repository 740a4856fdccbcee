# Into a village: the limit drops from 90 to 50 km/h at 800 m (config/maps/speed_limit_drop.xodr)
# and the rider, reactive with its HMI on, holds 25 m/s until the speed alert's warning reaches it.
road: ../maps/speed_limit_drop.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 25.0}
rider: riders/reactive.yaml
friction: 1.0
seed: 3
end: {distance: 1300}
