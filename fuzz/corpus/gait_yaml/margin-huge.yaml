name: tripod-huge-margin
groups: [[L1, R2, L3], [R1, L2, R3]]
limiter: while-returning
min_stability_margin: 1e308
