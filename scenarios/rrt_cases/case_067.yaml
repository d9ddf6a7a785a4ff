# crossing (case 67, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 909.4636497, y_m: 692.9889598, z_m: 566.0665916, heading_rad: 0.9390730341, goal_x_m: 2090.53635, goal_y_m: 2307.01104}
  - {id: 1, x_m: 2279.284139, y_m: 2126.670752, z_m: 570.5356403, heading_rad: 3.8188663, goal_x_m: 720.7158611, goal_y_m: 873.3292485}
planner: {seed: 68}
