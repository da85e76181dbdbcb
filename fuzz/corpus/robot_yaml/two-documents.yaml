mass: 60
---
mass: 70
