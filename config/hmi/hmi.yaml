# HMI manager (components/hmi): which warning the rider is shown, and how. SI units in brackets;
# ranges are enforced when loading, and an unknown key is an error.

node:
  startup_timeout: 2.0      # [s] 0.01-600

rate: 10.0                  # aras/hmi/command samples per second when nothing changes [Hz] 1-100
check_rate: 100.0           # silence and the minimum display time judged this often [Hz] 10-1000
# What is shown stays at least this long, unless something more urgent comes: an icon never
# flickers [s] 0-10.
min_display_time: 1.0

# A function whose instance of aras/warning has no sample for this long is silent, so unavailable:
# 2.5 periods of a 10 Hz function, so that a lost one is shown within 0.3 s [s] 0.01 up to the
# topic's deadline (0.3).
silent_after: 0.25
# The functions on this vehicle's bus; a silent one counts as unavailable, by name.
# `show_unavailable`: its UNAVAILABLE shows the "system unavailable" icon when nothing warns.
# `risk: {low, high}`: while the function is shown CAUTIONARY, its risk index (aras/warning) moves
# each intensity linearly from the setup's cautionary value (risk at or below `low`) to its
# imminent one (at or above `high`), so that the haptic throttle resists more as the risk grows
# [%] 0-100, low < high. Without it, and while CAUTIONARY is only held for min_display_time after
# the function dropped below it, CAUTIONARY drives the cautionary intensities (Table 1's step).
# The curve warning's risk index is initial jerk / -8 m/s^3 and the collision warning's required
# deceleration / 8 m/s^2: 37.5 % at their CAUTIONARY thresholds (-3 m/s^3, 3 m/s^2), 62.5 % at
# IMMINENT's (-5 m/s^3, 5 m/s^2). The speed alert's risk index is 0 % at both its thresholds (its
# overspeed past what its rules permit, over 20 km/h): no range.
functions:
  curve_warning: {show_unavailable: true, risk: {low: 37.5, high: 62.5}}  # [%]
  speed_alert: {show_unavailable: false}
  frontal_collision_warning: {show_unavailable: false, risk: {low: 37.5, high: 62.5}}  # [%]

# The paper's Table 1, and "off". Each level: `colour` (none | orange | red), `blink`, and the
# intensities [-] 0-1 of `throttle_haptic`, `glove_vibration` and `helmet_vibration` (optional, 0).
setup: effective            # acceptance | effective | off
setups:
  acceptance:               # for acceptance: the haptic throttle, a constant icon
    cautionary: {colour: orange, throttle_haptic: 0.4}
    imminent: {colour: red, throttle_haptic: 1.0}
  effective:                # for effectiveness: the vibrating glove, the red icon blinks
    cautionary: {colour: orange, glove_vibration: 0.4}
    imminent: {colour: red, blink: true, glove_vibration: 1.0}
  off: {log_only: true}     # chosen and published, no device driven: the baseline rides
