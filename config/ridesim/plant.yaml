# The ride simulator's motorcycle (components/ridesim/README.md). Its mass, geometry and wheels
# are the planner's, read from the planner's own file so the two never differ; below are the
# plant's extras, each optional (the defaults shown). Units SI.
vehicle_file: ../cw/cw.yaml   # its `vehicle:` section (m, h, rho_x, R, r, I_W, g)

plant:
  wheelbase: 1.45            # [m], 0.8..2.5
  rear_to_com: 0.70          # rear contact to the centre of mass [m]
  yaw_inertia: 40.0          # [kg m^2], 1..500
  front_tyre:
    cornering_stiffness: 12.0   # lateral force per load per rad of slip [1/rad], 1..50
    camber_stiffness: 0.9       # per rad of camber [1/rad], 0..3
    lateral_shape: 1.1          # magic formula C [-], 1..1.6
    lateral_curvature: 0.0      # magic formula E [-], -1..0.9
    slip_stiffness: 16.0        # longitudinal force per load per unit slip [-], 1..60
    longitudinal_shape: 1.4     # magic formula C [-], 1.05..1.8
  rear_tyre:
    cornering_stiffness: 12.0
    camber_stiffness: 0.9
  drag_area: 0.60            # C_d A [m^2], 0..3
  air_density: 1.2           # [kg/m^3]
  rolling_resistance: 0.015  # [-], 0..0.1
  engine_drag: 20.0          # closed-throttle drag torque at the top of the map [N m]
  idle_speed: 125.0          # [rad/s] (1200 rpm)
  engine_lag: 0.08           # [s]
  driveline_efficiency: 0.92 # [-]
  upshift_speed: 850.0       # [rad/s] (8100 rpm)
  downshift_speed: 350.0     # [rad/s] (3300 rpm)
  front_brake_gain: 5.0e-4   # brake force at the contact per circuit pressure [N/Pa]
  rear_brake_gain: 2.5e-4    # [N/Pa]
  brake_lag: 0.10            # [s]
  abs_efficiency: 0.95       # share of the friction limit ABS keeps [-]
  steer_lag: 0.04            # [s]
  max_steer: 0.6             # [rad]
