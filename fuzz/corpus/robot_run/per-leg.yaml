name: small
legs:
  FL:
    base: [0.46, 0.2]
    workspace: {inner_radius: 0.3, outer_radius: 0.55}
joint_limits_deg:
  knee: [-170, -5]
