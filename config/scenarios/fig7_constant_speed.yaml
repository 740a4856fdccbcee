# The paper's Fig. 7 case: a rider at constant speed, too high for the curve ahead. 22 m/s on
# the 400 m straight of config/maps/approach_curve.xodr (written for it) into its 60 m radius
# curve: 8 m/s^2 of lateral acceleration, twice a comfortable rider's. This rider never slows;
# the curve warning must warn 2-3 s before the curve.
road: ../maps/approach_curve.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 22.0}
rider: riders/constant_speed.yaml
friction: 1.0
seed: 7
end: {distance: 650}
