# Speed alert (components/speed_alert): the fused speed against the road ahead's legal limit.
# SI units in brackets; ranges are enforced when loading, and an unknown key is an error.

node:
  startup_timeout: 2.0       # inputs not received this long after start: UNAVAILABLE [s] 0.01-600

rate: 10.0                   # assessments and aras/warning samples per second [Hz] 1-100
# How far the fused speed may exceed a limit before it is too fast: 5 km/h. The fused speed is
# close to the true one; a speedometer may over-read by 10 % + 4 km/h, so a rider holding its
# needle on the limit is never warned [m/s] 0.1-10.
tolerance: 1.389
# A warning clears only once the speed is this far back below its threshold, so that a rider
# riding at limit + tolerance does not see it flicker: 2 km/h [m/s] 0-5.
hysteresis: 0.556
hold_time: 1.0               # a raised warning lasts at least this long [s] 0-10
# CAUTIONARY for a lower limit ahead once slowing to it (limit + tolerance) at this deceleration,
# after the reaction margin, needs at least the distance left to its start [m/s^2] 0.3-6.
comfortable_decel: 1.5
reaction_time: 1.0           # the reaction margin: ridden at the current speed first [s] 0-5
# Lower limits are looked for this far ahead; the road ahead (road.yaml ahead.length, 400 m)
# bounds it too [m] 10-5000.
look_ahead: 400.0
# Overspeed beyond what the rules permit now at which the risk index is 100 %: 20 km/h
# [m/s] 0.1-50.
full_risk_overspeed: 5.556
