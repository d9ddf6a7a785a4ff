# converging-many (case 130, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 1038.354837, y_m: 783.2634913, z_m: 339.6144164, heading_rad: 0.9985846766, goal_x_m: 1961.645163, goal_y_m: 2216.736509}
  - {id: 1, x_m: 1680.37682, y_m: 666.7583289, z_m: 334.1464887, heading_rad: 1.78398284, goal_x_m: 1319.62318, goal_y_m: 2333.241671}
  - {id: 2, x_m: 2216.736509, y_m: 1038.354837, z_m: 329.7096005, heading_rad: 2.569381003, goal_x_m: 783.2634913, goal_y_m: 1961.645163}
  - {id: 3, x_m: 2333.241671, y_m: 1680.37682, z_m: 339.5528012, heading_rad: 3.354779167, goal_x_m: 666.7583289, goal_y_m: 1319.62318}
  - {id: 4, x_m: 1961.645163, y_m: 2216.736509, z_m: 329.5773728, heading_rad: 4.14017733, goal_x_m: 1038.354837, goal_y_m: 783.2634913}
  - {id: 5, x_m: 1319.62318, y_m: 2333.241671, z_m: 342.744231, heading_rad: 4.925575494, goal_x_m: 1680.37682, goal_y_m: 666.7583289}
  - {id: 6, x_m: 783.2634913, y_m: 1961.645163, z_m: 335.4653644, heading_rad: 5.710973657, goal_x_m: 2216.736509, goal_y_m: 1038.354837}
  - {id: 7, x_m: 666.7583289, y_m: 1319.62318, z_m: 331.1054048, heading_rad: 6.49637182, goal_x_m: 2333.241671, goal_y_m: 1680.37682}
planner: {seed: 131}
