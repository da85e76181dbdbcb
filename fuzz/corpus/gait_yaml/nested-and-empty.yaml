name: "nested"
groups: [[[[[[FL]]]]], [], [FR, HL, HR]]
limiter: every-support-group
