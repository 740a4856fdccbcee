# The evaluation (components/eval, aras-eval). Units in brackets; ranges are enforced when
# loading, and an unknown key is an error. Paths are relative to this file or absolute.

# The rider envelope (rider_profile) and the friction ellipse the curve warning plans with: the
# g-g diagram of Fig. 6 and "beyond the envelope" are judged against the same ones.
curve_warning: ../cw/cw.yaml
# What counts as a curve (ahead.curve_curvature), the one definition the functions use.
road: ../road/road.yaml

# Fig. 10: mean throttle and longitudinal acceleration around each warning onset, per HMI setup.
response:
  functions: [curve_warning]  # whose onsets are averaged (aras/warning function names)
  before: 1.0               # window start before the onset [s]
  after: 5.0                # window end after the onset [s]
  step: 0.05                # sampling of the window [s]
  response_from: 0.5        # "mean after onset" from here to the window's end [s]
  min_separation: 5.0       # an onset this soon after a counted one belongs to it [s]

# Warnings against the simulator's truth (logs with aras/sim/truth).
truth:
  envelope_limit: 1.0       # a curve ridden above this envelope use is beyond the envelope [-]
  warn_window: 10.0         # an onset up to this long before a curve's entry is about it [s]
  # The last comfortable braking point of a curve: the latest place from which braking at this
  # keeps the rider holding its speed inside the envelope's lateral limit through the curve
  # (about 0.3 g, a driver's planned braking in curve-speed and collision warning practice)
  # [m/s^2] 0.5-10.
  comfortable_braking: 3.0
  # A curve warning is in time when its onset is from reaction_time [s] 0-10 to max_lead [s]
  # (above reaction_time, up to 60) before that point; later is late, earlier early.
  reaction_time: 1.0
  max_lead: 5.0
  false_alarm_use: 0.8      # a warning about a curve asking at most this of the envelope is false [-]

# Figs. 6 and 7, around one curve-warning onset of the first log given.
figures:
  onset: 1                  # the first onset = 1 [-]
  plans_before: 2.0         # Fig. 7: plans from this long before the onset [s]
  plans_after: 1.5          # up to this long after it [s]
  formats: [png, svg]
  python: /usr/bin/python3  # Debian's interpreter, with python3-matplotlib
