# converging-many (case 135, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 1695.105605, y_m: 571.2788676, z_m: 558.8636232, heading_rad: 1.777865006, goal_x_m: 1304.894395, goal_y_m: 2428.721132}
  - {id: 1, x_m: 2347.749775, y_m: 1073.49155, z_m: 568.6429845, heading_rad: 2.675462907, goal_x_m: 652.2502251, goal_y_m: 1926.50845}
  - {id: 2, x_m: 2362.021073, y_m: 1896.873794, z_m: 557.0791862, heading_rad: 3.573060809, goal_x_m: 637.9789269, goal_y_m: 1103.126206}
  - {id: 3, x_m: 1727.172921, y_m: 2421.401977, z_m: 560.5173623, heading_rad: 4.47065871, goal_x_m: 1272.827079, goal_y_m: 578.5980232}
  - {id: 4, x_m: 921.2589262, y_m: 2252.095678, z_m: 567.1054384, heading_rad: 5.368256611, goal_x_m: 2078.741074, goal_y_m: 747.9043223}
  - {id: 5, x_m: 551.1487639, y_m: 1516.445993, z_m: 555.6698911, heading_rad: 6.265854512, goal_x_m: 2448.851236, goal_y_m: 1483.554007}
  - {id: 6, x_m: 895.5429354, y_m: 768.4121406, z_m: 571.3608385, heading_rad: 7.163452413, goal_x_m: 2104.457065, goal_y_m: 2231.587859}
planner: {seed: 136}
