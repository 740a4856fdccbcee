# Frontal collision warning (components/fcw): the radar's target ahead against the rider's speed.
# SI units in brackets; ranges are enforced when loading, and an unknown key is an error.

node:
  startup_timeout: 2.0      # inputs not received this long after start: UNAVAILABLE [s] 0.01-600

rate: 20.0                  # assessments and aras/warning samples per second, the radar's [Hz] 1-100
# The rider brakes this long after the warning, holding the speed meanwhile; a motorcyclist's
# brake reaction averages about 0.46 s once acting, 1.0 s leaves room for noticing [s] 0-3.
reaction_time: 1.0
# The deceleration needed after the reaction not to reach the target: CAUTIONARY from a
# comfortable value, IMMINENT from hard braking, at most 0.68 g = 6.67 (ISO 15623) [m/s^2].
cautionary_decel: 3.0       # 0.5-6
imminent_decel: 5.0         # 0.5-6.67, above cautionary_decel
hysteresis: 0.5             # a level clears this far below its threshold [m/s^2] 0-3
hold_time: 1.0              # a raised level lasts at least this long [s] 0-10
full_risk_decel: 8.0        # required deceleration of a 100 % risk index [m/s^2] 1-20
# The target's braking, estimated from the radar's range rate (a two-state Kalman filter).
range_rate_noise: 0.1       # the radar's range rate, one sigma [m/s] 0.001-5
relative_jerk_noise: 10.0   # how fast a target changes its braking [m/s^3/sqrt(Hz)] 0.1-100
# A target counts when it lies in the lane ahead (from the road ahead's curvature), widened by
# lane_margin; without a road ahead, in a lane of fallback_lane_width along the yaw rate's path.
lane_margin: 0.3            # [m] 0-3
fallback_lane_width: 3.5    # [m] 1-10
