# converging-many (case 120, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 2275.675437, y_m: 1182.31381, z_m: 350.9610713, heading_rad: 2.752871545, goal_x_m: 724.3245629, goal_y_m: 1817.68619}
  - {id: 1, x_m: 2273.123421, y_m: 1823.847303, z_m: 353.83642, heading_rad: 3.538269708, goal_x_m: 726.8765793, goal_y_m: 1176.152697}
  - {id: 2, x_m: 1817.68619, y_m: 2275.675437, z_m: 365.7601488, heading_rad: 4.323667872, goal_x_m: 1182.31381, goal_y_m: 724.3245629}
  - {id: 3, x_m: 1176.152697, y_m: 2273.123421, z_m: 363.6541131, heading_rad: 5.109066035, goal_x_m: 1823.847303, goal_y_m: 726.8765793}
  - {id: 4, x_m: 724.3245629, y_m: 1817.68619, z_m: 350.2091108, heading_rad: 5.894464199, goal_x_m: 2275.675437, goal_y_m: 1182.31381}
  - {id: 5, x_m: 726.8765793, y_m: 1176.152697, z_m: 358.5670894, heading_rad: 6.679862362, goal_x_m: 2273.123421, goal_y_m: 1823.847303}
  - {id: 6, x_m: 1182.31381, y_m: 724.3245629, z_m: 362.6975403, heading_rad: 7.465260525, goal_x_m: 1817.68619, goal_y_m: 2275.675437}
  - {id: 7, x_m: 1823.847303, y_m: 726.8765793, z_m: 355.2687542, heading_rad: 8.250658689, goal_x_m: 1176.152697, goal_y_m: 2273.123421}
planner: {seed: 121}
