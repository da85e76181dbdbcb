name: big
leg_bases: {front_back: 1.2, left_right: 0.5}
return: {swing_speed: 0.2}
cycle_time: 0.05
