# Slows for curves early and gently, inside its own g-g envelope: a warning is never needed.
model: comfortable
lateral_accel: 3.5        # curve speeds sqrt(lateral_accel / |kappa|) [m/s^2]
braking: 2.0              # deceleration before curves [m/s^2]
accel: 1.2                # out of them [m/s^2]
profile_length: 300.0     # road ahead it plans over [m]
speed_limit_factor: 1.0   # keeps to the legal limit [-]
max_braking: 3.0          # never brakes harder [m/s^2]
