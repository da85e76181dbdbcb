name: typo
groups: [[L1, R2, L3], [R1, L2, R4]]
limiter: while-returning
