# near-miss (case 74, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 585.2549293, y_m: 1095.968497, z_m: 273.5843642, heading_rad: 0.4159198213, goal_x_m: 2414.745071, goal_y_m: 1904.031503}
  - {id: 1, x_m: 825.8238391, y_m: 725.2304227, z_m: 273.5843642, heading_rad: 0.8547121922, goal_x_m: 2138.695147, goal_y_m: 2233.994463}
planner: {seed: 75}
