# A seeded random command sequence (src/sim/random_commands.cpp): steps, ramps, holds, reversals,
# spins in place, curves, stops and speeds beyond the gaits' limits. The same seed gives the same
# table on every machine.
name: random-7
random:
  seed: 7
  duration: 60
