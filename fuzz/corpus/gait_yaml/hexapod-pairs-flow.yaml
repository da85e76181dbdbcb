{name: pairs, groups: [[L1, R1], [L2, R2], [L3, R3]], limiter: every-support-group, min_stability_margin: 0}
