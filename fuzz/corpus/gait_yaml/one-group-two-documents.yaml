name: one
groups: [[FL, FR, HL, HR]]
limiter: while-returning
---
name: two
