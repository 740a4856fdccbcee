# Expert rider: uses more of the tyres (about 70 % of the 8 m/s^2 friction ellipse) and changes
# acceleration faster, still with a margin to the adherence limit.
name: expert
ax_brake_max: 5.5    # comfortable braking deceleration [m/s^2]
ax_accel_max: 3.5    # comfortable acceleration [m/s^2]
ay_max: 5.5          # comfortable lateral acceleration [m/s^2]
jx_comfort: 5.0      # comfortable longitudinal jerk [m/s^3]
jpsi_comfort: 0.8    # comfortable yaw jerk [rad/s^3]
