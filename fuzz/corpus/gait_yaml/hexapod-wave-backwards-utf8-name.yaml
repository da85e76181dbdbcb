# a name with spaces, quotes and letters beyond ASCII: it loads (a comma would not)
name: "wave \"rückwärts\" #2"
groups: [[R3], [R2], [R1], [L3], [L2], [L1]]
limiter: every-support-group
