# converging-many (case 155, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 1667.065373, y_m: 642.3965112, z_m: 423.6355568, heading_rad: 1.763191657, goal_x_m: 1332.934627, goal_y_m: 2357.603489}
  - {id: 1, x_m: 2326.239094, y_m: 1215.881113, z_m: 434.6214951, heading_rad: 2.810389208, goal_x_m: 673.7609059, goal_y_m: 1784.118887}
  - {id: 2, x_m: 2159.173721, y_m: 2073.484601, z_m: 421.4170472, heading_rad: 3.857586759, goal_x_m: 840.8262787, goal_y_m: 926.5153986}
  - {id: 3, x_m: 1332.934627, y_m: 2357.603489, z_m: 425.5945766, heading_rad: 4.90478431, goal_x_m: 1667.065373, goal_y_m: 642.3965112}
  - {id: 4, x_m: 673.7609059, y_m: 1784.118887, z_m: 432.0556215, heading_rad: 5.951981861, goal_x_m: 2326.239094, goal_y_m: 1215.881113}
  - {id: 5, x_m: 840.8262787, y_m: 926.5153986, z_m: 424.907632, heading_rad: 6.999179413, goal_x_m: 2159.173721, goal_y_m: 2073.484601}
planner: {seed: 156}
