# near-miss (case 26, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 929.9529213, y_m: 2321.61203, z_m: 380.2012718, heading_rad: -0.9642331723, goal_x_m: 2070.047079, goal_y_m: 678.3879699}
  - {id: 1, x_m: 1268.516771, y_m: 482.8187026, z_m: 380.2012718, heading_rad: 1.347034005, goal_x_m: 1712.316192, goal_y_m: 2432.957691}
planner: {seed: 27}
