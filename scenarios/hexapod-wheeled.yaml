# The six-legged leg-wheel robot of robots/hexapod-wheeled.yaml: straight in tripod, a curve to the
# left, a spin in place, then the wave gait (one leg at a time) from 24 s, changed while the robot
# walks (docs/algorithm.md §14). Rows are [t [s], v [m/s], w [rad/s], gait].
name: hexapod-wheeled
robot: ../robots/hexapod-wheeled.yaml
gait: tripod
duration: 36
commands:
  - [0, 0.3, 0]        # straight
  - [8, 0.3, 0]
  - [8, 0.3, 0.3]      # a curve to the left
  - [14, 0.3, 0.3]
  - [14, 0, -0.3]      # a spin in place to the right
  - [20, 0, -0.3]
  - [20, 0.2, 0]       # straight
  - [24, 0.2, 0, wave] # the wave gait from here on
  - [36, 0.2, 0]
