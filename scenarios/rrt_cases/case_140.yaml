# converging-many (case 140, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 852.1648086, y_m: 2092.213846, z_m: 307.8856613, heading_rad: 5.54261125, goal_x_m: 2147.835191, goal_y_m: 907.7861544}
  - {id: 1, x_m: 663.2101696, y_m: 1235.06519, z_m: 301.0401793, heading_rad: 6.589808801, goal_x_m: 2336.78983, goal_y_m: 1764.93481}
  - {id: 2, x_m: 1311.045361, y_m: 642.851344, z_m: 298.6419394, heading_rad: 7.637006352, goal_x_m: 1688.954639, goal_y_m: 2357.148656}
  - {id: 3, x_m: 2147.835191, y_m: 907.7861544, z_m: 307.0217801, heading_rad: 8.684203903, goal_x_m: 852.1648086, goal_y_m: 2092.213846}
  - {id: 4, x_m: 2336.78983, y_m: 1764.93481, z_m: 303.9698497, heading_rad: 9.731401454, goal_x_m: 663.2101696, goal_y_m: 1235.06519}
  - {id: 5, x_m: 1688.954639, y_m: 2357.148656, z_m: 300.4594699, heading_rad: 10.77859901, goal_x_m: 1311.045361, goal_y_m: 642.851344}
planner: {seed: 141}
