# Digital road node (components/road). Units in brackets; unknown keys are errors.

node:
  startup_timeout: 2.0     # no vehicle state this long after start: DEGRADED [s]

map: ../maps/approach_curve.xodr   # OpenDRIVE file, relative to this file or absolute
rate: 10.0                 # aras/road/ahead publications per second [Hz]

ahead:
  length: 400.0            # road ahead published [m], >= the planner's horizon
  step: 1.0                # sample spacing along the lane centre [m]
  # A curve starts where |kappa| reaches this (radius 500 m): the one definition of a curve. The
  # ARAS functions take the distance to the next curve from the road ahead, and aras-plan reads it
  # here too [1/m].
  curve_curvature: 0.002

matching:
  max_off_lane: 1.0        # valid up to this far outside the matched lane [m]
  max_heading_error: 1.0   # valid up to this heading error to the lane [rad]
  search_radius: 25.0      # roads considered within this of the position [m]
  switch_margin: 2.0       # another, unlinked road must fit this much better [m]
  switch_after: 3          # ... in this many consecutive fixes [-]
  retain_distance: 5.0     # the current road is kept while within this of a lane [m]
  lane_hysteresis: 0.5     # the current lane is kept this far past its border [m]
