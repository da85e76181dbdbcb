# The straight command of Fig. 11 of the paper (spec/pedm.md §7): the speed rises slowly from 0 to
# 0.2 m/s over 0-12 s, stays at 0.2 m/s for 12-20 s, then rises to 0.6 m/s by 40 s and holds till
# 45 s. The trot limit of Chariot III is about 0.32 m/s, so the last ramp rises past it: the duty
# factor falls to 0.5 and the limited speed then stays constant.
# Rows are [t [s], v [m/s], w [rad/s]].
name: paper-fig11
duration: 45
commands:
  - [0, 0, 0]
  - [12, 0.2, 0]    # slow rise
  - [20, 0.2, 0]    # constant stretch
  - [40, 0.6, 0]    # rise past the trot limit
  - [45, 0.6, 0]
