# Chariot III's trot written out: the diagonal pairs, the limiter of trot and pace.
name: trot-by-names
groups: [[FL, HR], [FR, HL]]
limiter: while-returning
