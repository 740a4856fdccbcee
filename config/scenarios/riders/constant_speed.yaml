# The paper's Fig. 7 rider: holds its set speed (the scenario's start speed unless set_speed is
# given), follows the lane centre, never slows for a curve. Keys and units:
# config/scenarios/README.md.
model: constant_speed
preview_time: 0.35        # the lane's curvature is read this far ahead [s]
max_lean: 0.9             # never asks for more lean [rad]
accel: 1.5                # [m/s^2]
