# altitude-offset (case 3, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1272.390521, y_m: 2473.752497, z_m: 454.679856, heading_rad: -1.341174309, goal_x_m: 1727.609479, goal_y_m: 526.2475031}
  - {id: 1, x_m: 500.2219844, y_m: 1521.069399, z_m: 466.300301, heading_rad: -0.02107095846, goal_x_m: 2499.778016, goal_y_m: 1478.930601}
planner: {seed: 4}
