# converging (case 28, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1097.431717, y_m: 782.7645189, z_m: 542.5178061, heading_rad: 1.059335863, goal_x_m: 1902.568283, goal_y_m: 2217.235481}
  - {id: 1, x_m: 2057.731037, y_m: 895.4968588, z_m: 554.814975, heading_rad: 2.315972924, goal_x_m: 942.2689627, goal_y_m: 2104.503141}
  - {id: 2, x_m: 2247.26502, y_m: 1843.631994, z_m: 545.2959173, heading_rad: 3.572609985, goal_x_m: 752.7349797, goal_y_m: 1156.368006}
  - {id: 3, x_m: 1404.104144, y_m: 2316.879393, z_m: 542.9912368, heading_rad: 4.829247047, goal_x_m: 1595.895856, goal_y_m: 683.1206072}
  - {id: 4, x_m: 693.4680812, y_m: 1661.227236, z_m: 550.6720646, heading_rad: 6.085884108, goal_x_m: 2306.531919, goal_y_m: 1338.772764}
planner: {seed: 29}
