# The comfortable rider on the curvy road with a harder sensor day, for fusion and the gateway:
# gyro and accelerometer biases, 1 % of frames lost, a 10 s GNSS outage (a tunnel), and one of
# each injected fault.
road: ../maps/curves.xodr
start: {road: "1", lane: -1, s: 0.0, speed: 22.0}
rider: riders/comfortable.yaml
friction: 1.0
seed: 13
sensors:
  gyro_noise: 0.004
  gyro_bias: {x: 0.002, y: -0.001, z: 0.003}
  accel_bias: {x: 0.05, y: -0.03, z: 0.0}
  gnss_position_noise: 0.8
  dropout: 0.01
  gnss_outages:
    tunnel: {from: 20.0, to: 30.0}
faults:
  imu_crc: {kind: bad_crc, message: IMU_Rates, at: 5.0, duration: 0.3}
  wheel_counter: {kind: counter_jump, message: VIF_WheelSpeed, at: 8.0, jump: 6}
  gnss_silent: {kind: stale, message: GNSS_Velocity, at: 12.0, duration: 1.0}
  throttle_range: {kind: out_of_range, message: VIF_RiderInput, signal: VIF_Throttle, value: 102,
                   at: 15.0, duration: 0.2}
  accelerometer: {kind: fault_bit, message: IMU_Accel, at: 35.0, duration: 0.5}
end: {end_of_road: true}
