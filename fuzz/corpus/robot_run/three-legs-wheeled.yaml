# Three legs and two wheels: two front legs, and one behind with its hip on the centre line and its
# sector to the left; the centre of mass a little ahead of the axle. No built-in gait: driven one
# leg at a time.
name: Tricycle
mass: 40.0
center_of_mass: [0.05, 0.0]
hip_height: 0.30
cycle_time: 0.030
hardware_cycle: 0.005
limits:
  max_speed: 1.0
  max_yaw_rate: 1.0
wheels: {diameter: 0.6, tread: 0.58}
links:
  hip_offset: 0.08
  thigh: 0.30
  shank: 0.38
joint_limits_deg:
  hip_yaw: [-110, 110]
  hip_pitch: [-90, 90]
  knee: [-170, -5]
legs:
  - {name: L, hip: [0.60, 0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 50, to_deg: 110}}
  - {name: R, hip: [0.60, -0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -110, to_deg: -50}}
  - {name: T, hip: [-0.60, 0.0], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 60, to_deg: 120}}
return:
  lift_height: 0.15
  lift_speed: 0.5
  swing_speed: 0.5
  place_speed: 0.5
  margin_time: 0.06
actuators:
  hip_yaw_power: 40
  hip_pitch_power: 60
  knee_power: 60
  wheel_power: 40
