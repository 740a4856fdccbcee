# Novice rider: a smaller envelope (three quarters of the normal rider's) and gentler jerks, so
# the plan slows earlier and the warnings come sooner.
name: novice
ax_brake_max: 3.0    # comfortable braking deceleration [m/s^2]
ax_accel_max: 2.0    # comfortable acceleration [m/s^2]
ay_max: 3.0          # comfortable lateral acceleration [m/s^2]
jx_comfort: 3.0      # comfortable longitudinal jerk [m/s^3]
jpsi_comfort: 0.45   # comfortable yaw jerk [rad/s^3]
