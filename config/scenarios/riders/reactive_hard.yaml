# The reactive rider who brakes hard when warned (an emergency stop): for a warning of a car
# braking ahead, where the curve's 3 m/s^2 would not be enough.
model: reactive
reaction_time: 1.0        # the paper's Fig. 10 average [s]
reaction_braking: 6.5     # [m/s^2]
hmi: true                 # false: ignores the HMI (the baseline rides)
