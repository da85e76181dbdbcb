# Chariot III's legs without the wheels: a four-legged walker, for which no gait is statically
# stable (docs/robots.md); it loads, and the planner refuses every gait.
name: Chariot III without wheels
mass: 65.0
center_of_mass: [0.0, 0.0]
hip_height: 0.30
cycle_time: 0.030
hardware_cycle: 0.005
limits:
  max_speed: 1.0
  max_yaw_rate: 1.5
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
  - {name: FL, hip: [0.46, 0.20], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 30, to_deg: 110}}
  - {name: FR, hip: [0.46, -0.20], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -110, to_deg: -30}}
  - {name: HL, hip: [-0.46, 0.20], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: 70, to_deg: 150}}
  - {name: HR, hip: [-0.46, -0.20], sector: {inner_radius: 0.30, outer_radius: 0.60, from_deg: -150, to_deg: -70}}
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
