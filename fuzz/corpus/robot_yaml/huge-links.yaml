links:
  thigh: 1e200
  shank: 1e200
