# A slow car in the next lane of the curvy road (config/maps/curves.xodr), which the comfortable
# rider passes: in the S-bends the radar sees it almost straight ahead, but it is no hazard, and
# the frontal collision warning must say so (NONE), predicting the lane from the road's curvature.
road: ../maps/curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 22.0}
rider: riders/comfortable.yaml
friction: 1.0
seed: 17
lead: {gap: 60.0, speed: 10.0, lane_offset: 3.5}
end: {distance: 700}
