# Curve Warning planner and node (components/cw). Units in brackets; ranges are enforced when
# loading, and an unknown key is an error.

node:
  startup_timeout: 2.0      # inputs not received this long after start make the node DEGRADED [s]

# Rider class: novice, normal or expert (profiles/NAME.yaml), or a path to a profile file.
rider_profile: normal

planner:
  # fast: the structured interior point of the cw core, converged, the same OCP at a cost
  # linear in the nodes (shipped: in the demo's whole chain on the wall clock its p99 is 17 ms
  # where Ipopt's is 483 ms, components/cw/README.md); ipopt: the reference (Ipopt + MUMPS),
  # the tests' too; rti: the structured solver's real-time iterations, rti_iterations Newton
  # steps per plan from the previous one (the first plan converges). Ipopt is the fallback of
  # fast and rti when they fail.
  solver: fast
  rti_iterations: 1         # [-] 1-20
  ipopt_fallback: true      # a failed fast or rti solve is solved again by Ipopt in the time left
  rate: 10.0                # plans per second, or as fast as the solver allows below it [Hz]
  nodes: 101                # collocation nodes [-] >= 101
  # The horizon is max(min_horizon, horizon_time of travel): a comfortable stop and a curve's
  # entry fit inside it up to 40 m/s. It is shortened to max_step_time of travel per node step
  # (the roll mode's collocation oscillates on longer steps), and to the road ahead.
  min_horizon: 250.0        # [m]
  horizon_time: 8.0         # [s]
  max_step_time: 0.1        # [s]
  # The delayed-response preview: the manoeuvre's first response_time keeps the rider's present
  # longitudinal acceleration, as a rider does until it has been warned and has reacted (the
  # paper's Fig. 10: about 1 s). The warning asks whether the rider can still ride the road
  # ahead comfortably when it starts acting only then. 0: the paper's preview, acting at once
  # [s] 0-3.
  response_time: 1.0
  # The plan ends steady on the lane's mean curvature over this much travel before its end (a
  # jump in curvature there must not ask for a jump in roll) [s].
  terminal_curvature_time: 1.0
  # Envelope use at which, in a steady turn, comfort balances travel time: the apex of a curve
  # of radius R comes out near sqrt(envelope_use * ay_max * R).
  envelope_use: 0.95        # [-]
  jerk_weight: 0.05         # one second at the comfortable jerk costs this many seconds [-]
  excess_weight: 100.0      # one second one envelope unit outside the envelope costs this [-]
  adherence_weight: 1000.0  # the same outside the friction ellipse, its own slack [-]
  lane_weight: 1000.0       # the same per metre past the lane limits (margin included) [1/m]
  max_lane_excess: 2.0      # a plan may go this far past them rather than fail [m]
  # The measured roll and roll rate are soft at the plan's start (hang-off, IMU mounting and
  # fusion bias them): one standard deviation off costs initial_roll_weight seconds. The roll's
  # is the state's roll_std, at least min_roll_std.
  initial_roll_weight: 0.05 # [-]
  min_roll_std: 0.05        # [rad]
  roll_rate_std: 0.1        # [rad/s]
  jerk_bound_factor: 3.0    # hard jerk bounds, multiples of the rider's comfortable jerk [-]
  lane_margin: 0.75         # kept clear of each usable lane border: rider, lean, margin [m]
  min_speed: 1.0            # [m/s]
  max_speed: 80.0           # [m/s]
  max_roll: 1.0             # [rad]
  max_heading: 0.6          # heading relative to the lane [rad]
  recovery_time: 1.0        # an offset outside the lane margin is corrected over this [s]
  max_solve_time: 0.08      # wall-time cap of a warm-started solve [s]
  max_cold_solve_time: 1.0  # wall-time cap of a cold solve (first plan, after a reset) [s]
  restart_after: 2          # solves in a row without convergence, then the next starts cold [-]
  max_iterations: 100       # [-]
  tolerance: 1.0e-3         # Ipopt convergence tolerance [-]

# Sport-tourer with rider (paper Fig. 2).
vehicle:
  m: 270.0                  # vehicle and rider mass [kg]
  h: 0.64                   # centre of mass height [m]
  rho_x: 0.36               # roll radius of gyration [m]
  R: 0.30                   # wheel rolling radius [m]
  r: 0.07                   # tyre cross-section radius [m]
  I_W: 1.4                  # spin inertia of the wheels [kg m^2]
  g: 9.81                   # [m/s^2]

# Tyre adherence ellipse (paper Eq. 9), dry asphalt.
friction:
  ax_max: 8.0               # [m/s^2]
  ay_max: 8.0               # [m/s^2]

# Warning levels from the preview's initial longitudinal jerk (paper 2.2); calibration in
# README.md, "Curve Warning". The distance to the next curve is the road ahead's (what counts as a
# curve: road/road.yaml, ahead.curve_curvature).
warning:
  jerk_window: 0.3          # initial jerk = mean over this long from the plan's response time [s]
  cautionary_jerk: -3.0     # [m/s^3]
  imminent_jerk: -5.0       # [m/s^3]
  hysteresis: 1.0           # a level clears this far above its threshold [m/s^3]
  hold_time: 0.5            # a raised level lasts at least [s]
  # IMMINENT when the plan must leave the envelope by more than the state held to its response
  # time already does (envelope units), between excess_recovery_time and excess_horizon after
  # that response: what the rider must change, not where the rider is.
  imminent_excess: 0.05     # [-]
  excess_recovery_time: 0.5 # [s]
  excess_horizon: 3.0       # [s]
  # The same for the friction ellipse (its squared norm: 0.02 is 1 % past adherence) and for the
  # lane limits, anywhere in the plan past excess_recovery_time [-], [m].
  imminent_adherence: 0.02
  imminent_lane_excess: 0.1
  recommendation_time: 0.5  # recommended acceleration = plan a_x this long after the response [s]
  # The jerk warns only when the plan slows the rider below its present speed by more than
  # min_slowing [m/s] 0-10 after the response, braking at least min_braking [m/s^2] 0-10 by
  # recommendation_time after it (later by the time a held acceleration takes to close at the
  # cautionary jerk): a plan that only eases the throttle asks for no braking.
  min_slowing: 0.5
  min_braking: 0.5
  full_risk_jerk: -8.0      # initial jerk of a 100 % risk index [m/s^3]
  unavailable_after: 1.0    # no converged plan for this long: UNAVAILABLE [s]
  stale_plan_fraction: 0.5  # ridden past this much of the last converged plan: UNAVAILABLE [-]
  # A degraded plan (solver overran or failed, the last one shifted) is judged by the hardest
  # constant braking that takes the current speed down to the plan's speed at a node at least
  # stale_lookahead_time ahead, as a fraction of the rider's comfortable braking: CAUTIONARY from
  # the first, IMMINENT from the second (where the initial jerk gives them on converged plans).
  stale_cautionary_braking: 0.6    # [-]
  stale_imminent_braking: 0.75     # [-]
  stale_lookahead_time: 0.5        # [s]
  min_speed: 3.0            # below it the curve warning says NONE, "does not judge" [m/s]
