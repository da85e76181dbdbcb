# The gait's name is a cell of log.csv's last column: with a comma it loaded, and every log of a
# run with it had one field too many in each row (read_log_csv refused it). Now refused.
name: "fast, smooth"
groups: [[FL, HR], [FR, HL]]
limiter: while-returning
