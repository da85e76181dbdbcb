name: creep-hind-first
groups: [[HR], [FR], [HL], [FL]]
limiter: every-support-group
min_stability_margin: 0.01
