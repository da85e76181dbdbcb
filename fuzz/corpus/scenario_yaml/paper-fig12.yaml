# The commands of Fig. 12 / Fig. 15 of the paper (spec/pedm.md §7): straight, a spin in place to
# the right, straight, a curve to the left, straight, a curve to the right while the speed is
# lowered from 0.5 to 0.1 m/s, then straight at 0.1 m/s. Changes are steps (two rows at one time).
# Rows are [t [s], v [m/s], w [rad/s]]; paper-fig12.csv is the same table.
name: paper-fig12
duration: 40
commands:
  - [0, 0.5, 0]      # straight
  - [10, 0.5, 0]
  - [10, 0, -0.5]    # spin in place to the right
  - [15, 0, -0.5]
  - [15, 0.5, 0]     # straight
  - [20, 0.5, 0]
  - [20, 0.5, 0.3]   # curve to the left
  - [25, 0.5, 0.3]
  - [25, 0.5, 0]     # straight
  - [30, 0.5, 0]
  - [30, 0.5, -0.3]  # curve to the right, speed lowered linearly 0.5 -> 0.1
  - [35, 0.1, -0.3]
  - [35, 0.1, 0]     # straight, slow
  - [40, 0.1, 0]
