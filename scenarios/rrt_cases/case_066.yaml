# head-on (case 66, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 885.7446121, y_m: 710.8927079, z_m: 442.6910401, heading_rad: 0.9093543205, goal_x_m: 2114.255388, goal_y_m: 2289.107292}
  - {id: 1, x_m: 2115.246659, y_m: 2288.335669, z_m: 440.5536723, heading_rad: 4.050946974, goal_x_m: 886.7358835, goal_y_m: 710.1210843}
planner: {seed: 67}
