# low-altitude (case 177, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1361.679908, y_m: 1875.323264, z_m: 140.6054972, heading_rad: -1.217704833, goal_x_m: 1561.963492, goal_y_m: 1331.865784}
  - {id: 1, x_m: 1432.127081, y_m: 1105.800473, z_m: 137.5756891, heading_rad: 1.400289045, goal_x_m: 1527.188565, goal_y_m: 1657.908626}
planner: {seed: 178}
