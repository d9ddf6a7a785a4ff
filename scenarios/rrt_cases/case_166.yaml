# shared-thermal (case 166, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 2418.050039, y_m: 1547.099433, z_m: 330.9863171, heading_rad: 3.192851489, goal_x_m: 1418.183559, goal_y_m: 1506.008742}
  - {id: 1, x_m: 1738.898841, y_m: 2387.671997, z_m: 329.5756757, heading_rad: 4.44948855, goal_x_m: 1483.013093, goal_y_m: 1439.787907}
  - {id: 2, x_m: 729.5975647, y_m: 2001.512032, z_m: 328.0615259, heading_rad: 5.706125611, goal_x_m: 1576.127823, goal_y_m: 1439.371169}
  - {id: 3, x_m: 784.9662694, y_m: 922.2794843, z_m: 334.7557569, heading_rad: 6.962762673, goal_x_m: 1557.777824, goal_y_m: 1550.776316}
  - {id: 4, x_m: 1828.487287, y_m: 641.4370538, z_m: 320.0448533, heading_rad: 8.219399734, goal_x_m: 1476.022485, goal_y_m: 1545.685785}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 167}
