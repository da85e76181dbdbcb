# A ripple gait for the hexapods: three groups of two legs, each a leg of one side with a leg of
# the other side at another place along the body, returning in turn; four legs stay down. The
# creep limiter holds every support group against the return before it.
name: ripple
groups: [[L1, R3], [R2, L3], [R1, L2]]
limiter: every-support-group
