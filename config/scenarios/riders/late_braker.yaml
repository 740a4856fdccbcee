# Brakes for curves, but late and hard: fast curve speeds and a hard deceleration just before.
model: late_braker
lateral_accel: 6.5        # [m/s^2]
braking: 6.5              # [m/s^2]
accel: 2.5                # [m/s^2]
profile_length: 200.0     # [m]
max_braking: 8.0          # [m/s^2]
