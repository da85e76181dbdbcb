name: r
gait: pace
robot: r.yaml
random: {seed: 3, duration: 20, max_speed: 0.5, min_segment: 0.2, max_segment: 2}
