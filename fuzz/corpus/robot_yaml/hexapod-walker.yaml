# A six-legged walker without wheels: the hexapod's legs alone carry it.
# Legs L1, R1 (front), L2, R2 (middle), L3, R3 (hind); sector angles counter-clockwise from the
# body's forward (+x) axis, each sector running counter-clockwise from from_deg to to_deg.
# Built-in gaits: tripod ({L1, R2, L3} and {R1, L2, R3} in turn) and wave (one leg at a time).
name: Hexapod walker
mass: 65.0
center_of_mass: [0.0, 0.0]
hip_height: 0.30
cycle_time: 0.030
hardware_cycle: 0.005
limits:
  max_speed: 1.0
  max_yaw_rate: 1.0
wheels: none
links:
  hip_offset: 0.08
  thigh: 0.30
  shank: 0.38
joint_limits_deg:
  hip_yaw: [-110, 110]
  hip_pitch: [-90, 90]
  knee: [-170, -5]
legs:
  - {name: L1, hip: [0.60, 0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 50, to_deg: 110}}
  - {name: R1, hip: [0.60, -0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -110, to_deg: -50}}
  - {name: L2, hip: [0.00, 0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 60, to_deg: 120}}
  - {name: R2, hip: [0.00, -0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -120, to_deg: -60}}
  - {name: L3, hip: [-0.60, 0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 70, to_deg: 130}}
  - {name: R3, hip: [-0.60, -0.25], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -130, to_deg: -70}}
return:
  lift_height: 0.15
  lift_speed: 0.5
  swing_speed: 0.5
  place_speed: 0.5
  margin_time: 0.06
actuators:
  hip_yaw_power: 40
  hip_pitch_power: 150   # the legs alone carry the body: a stronger hip pitch (docs/physics.md)
  knee_power: 60
  wheel_power: 40
