# Slows for curves early and gently, inside its own g-g envelope: a warning is never needed. At
# most 0.8 of the normal rider's 4 m/s^2 lateral envelope, the evaluation's comfortable share,
# and braking at 1.5 m/s^2 from far enough that it is slowing before the curve warning's lead
# (1-5 s before the last comfortable braking point) begins: braking at 2 m/s^2 from its last
# point, it held its speed until about 1.5 s before that braking point, as a rider riding on.
model: comfortable
lateral_accel: 3.2        # curve speeds sqrt(lateral_accel / |kappa|): 0.8 of the normal envelope [m/s^2]
braking: 1.5              # deceleration before curves [m/s^2]
accel: 1.2                # out of them [m/s^2]
profile_length: 300.0     # road ahead it plans over [m]
speed_limit_factor: 1.0   # keeps to the legal limit [-]
max_braking: 3.0          # never brakes harder [m/s^2]
