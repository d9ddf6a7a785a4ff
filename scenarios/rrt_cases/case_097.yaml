# crossing (case 97, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 761.7830982, y_m: 825.4365813, z_m: 260.7678059, heading_rad: 0.7403731425, goal_x_m: 2238.216902, goal_y_m: 2174.563419}
  - {id: 1, x_m: 2476.5963, y_m: 1715.080606, z_m: 266.3401804, heading_rad: 3.35836702, goal_x_m: 523.4037002, goal_y_m: 1284.919394}
planner: {seed: 98}
