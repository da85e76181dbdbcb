name: [not, a, string]
groups: {a: [FL, HR], b: [FR, HL]}
limiter: while-returning
extra: 1
