# The hexapods' tripod gait written out (the same groups as the built-in tripod): the front and
# hind legs of one side return with the middle leg of the other, the limiter of trot and pace.
name: tripod-by-names
groups: [[L1, R2, L3], [R1, L2, R3]]
limiter: while-returning
