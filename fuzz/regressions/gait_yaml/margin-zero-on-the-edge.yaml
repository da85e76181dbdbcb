# Lifting L1, R1 and L3 leaves the centre of mass on the line between the reference points of L2
# and R2 (margin 0.000 m). With min_stability_margin 0 it loaded, and the walker's centre of mass
# was 0.105 m outside the support polygon at cycle 41 of the gait case (fuzz/gait_case.hpp); the
# wheeled hexapod's on its edge. Now refused for every robot: the centre of mass must be strictly
# inside.
name: edge
groups: [[L1, R1, L3], [L2, R2, R3]]
limiter: while-returning
min_stability_margin: 0
