# Each side returns at once: stable on the wheels of the hexapod with wheels, not for the walker.
name: sides
groups:
  - [L1, L2, L3]
  - [R1, R2, R3]
limiter: while-returning
