# Sensor fusion (aras-fusion): the estimator's options. Every key of `fusion:` is optional (the
# defaults shown); units SI.
node:
  startup_timeout: 2.0        # a sensor topic silent this long after start is lost [s]

vehicle_file: ../cw/cw.yaml   # the motorcycle: the planner's `vehicle:` section
road_file: ../road/road.yaml  # its `map`'s geoReference places the GNSS fixes
# map: ../maps/other.xodr     # instead of road_file's map (a launch file that rides another road)

fusion:
  roll_aiding: accelerometer  # accelerometer | kinematic_lean | both: what observes roll besides the gyro
  jerk_noise: 2.0             # longitudinal jerk [m/s^3/sqrt(Hz)]
  yaw_jerk_noise: 1.0         # [rad/s^3/sqrt(Hz)]
  roll_jerk_noise: 15.0       # [rad/s^3/sqrt(Hz)]
  gyro_bias_walk: 2.0e-4      # [rad/s/sqrt(s)]
  gyro_noise: 0.003           # [rad/s]
  accel_noise: 0.2            # with what the model leaves out [m/s^2]
  wheel_speed_noise: 0.05     # the rolling front wheel [m/s]
  driven_wheel_noise: 0.4     # the driven rear wheel [m/s]
  braking_wheel_noise: 0.6    # a braked front wheel [m/s]
  gnss_speed_noise: 0.1       # [m/s]
  gnss_course_noise: 0.03     # [rad]
  kinematic_lean_noise: 0.02  # [rad]
  gnss_latency: 0.05          # [s]
  min_course_speed: 3.0       # [m/s]
  gate: 13.8                  # NIS gate of a fix [-]
  reacquire_after: 3.0        # [s]
  degraded_after: 2.0         # [s] without an accepted fix: DEGRADED
  invalid_after: 30.0         # [s]: not valid
  max_prediction_step: 0.02   # a longer gap between samples is integrated in such steps [s]
  restart_after: 1.0          # no sensor sample this long: start again from the next fix [s]
