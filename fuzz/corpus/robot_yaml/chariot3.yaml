# Chariot III (Tohoku University): the leg-wheel robot of the paper (spec §1).
# Lengths in metres, angles in degrees, speeds in m/s, times in seconds, powers in watts.
name: Chariot III
mass: 65.0
center_of_mass: [0.0, 0.0]
hip_height: 0.30
cycle_time: 0.030
hardware_cycle: 0.005
limits:
  max_speed: 1.0
  max_yaw_rate: 1.5
wheels:
  diameter: 0.6
  tread: 0.58
links:
  hip_offset: 0.08
  thigh: 0.30
  shank: 0.38
joint_limits_deg:
  hip_yaw: [-110, 110]
  hip_pitch: [-90, 90]
  knee: [-170, -5]
leg_bases:
  front_back: 0.92
  left_right: 0.40
workspace:
  inner_radius: 0.30
  outer_radius: 0.60
  angle_min_deg: -20
  angle_max_deg: 60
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
# Optional per-leg overrides, e.g.
# legs:
#   FL: {base: [0.46, 0.20], workspace: {inner_radius: 0.3, outer_radius: 0.6, angle_min_deg: -20, angle_max_deg: 60}}
