name: missing
groups: [[FL, HR], [FR]]
limiter: while-returning
