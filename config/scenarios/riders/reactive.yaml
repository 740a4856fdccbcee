# The constant-speed rider who reacts to the HMI: reaction_time after a warning is shown
# (HMI_Command on CAN), closes the throttle and brakes at reaction_braking until it clears.
model: reactive
reaction_time: 1.0        # the paper's Fig. 10 average [s]
reaction_braking: 3.0     # [m/s^2]
hmi: true                 # false: ignores the HMI (the baseline rides)
