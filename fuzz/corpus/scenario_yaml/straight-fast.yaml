# Straight at 0.6 m/s for 30 s, above the limit of every gait: the limiter bites all the way, and
# the steady state (limited speed, duty factor, stride) is what the tests look at.
# Rows are [t [s], v [m/s], w [rad/s]].
name: straight-fast
duration: 30
commands:
  - [0, 0.6, 0]
  - [30, 0.6, 0]
