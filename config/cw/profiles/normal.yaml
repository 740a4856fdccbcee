# Normal rider. Naturalistic riding data show accelerations beyond +-4 m/s^2 only 0.5 % of the
# time, so the comfortable envelope is 4 m/s^2 lateral and braking; riders accelerate less hard
# than they brake (2.5 m/s^2), and change acceleration at about 4 m/s^3.
name: normal
ax_brake_max: 4.0    # comfortable braking deceleration [m/s^2]
ax_accel_max: 2.5    # comfortable acceleration [m/s^2]
ay_max: 4.0          # comfortable lateral acceleration [m/s^2]
jx_comfort: 4.0      # comfortable longitudinal jerk [m/s^3]
jpsi_comfort: 0.6    # comfortable yaw jerk [rad/s^3]
