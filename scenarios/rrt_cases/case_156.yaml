# shared-thermal (case 156, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 2361.550511, y_m: 1378.845571, z_m: 388.9156127, heading_rad: 3.001885044, goal_x_m: 1410.370825, goal_y_m: 1505.244812}
  - {id: 1, x_m: 1881.458459, y_m: 2281.94445, z_m: 389.1723013, heading_rad: 4.258522106, goal_x_m: 1467.605754, goal_y_m: 1450.210422}
  - {id: 2, x_m: 874.2037818, y_m: 2104.422677, z_m: 381.7936267, heading_rad: 5.515159167, goal_x_m: 1548.890967, goal_y_m: 1454.796653}
  - {id: 3, x_m: 731.7782082, y_m: 1091.609308, z_m: 379.8865732, heading_rad: 6.771796228, goal_x_m: 1564.474517, goal_y_m: 1534.077417}
  - {id: 4, x_m: 1651.00904, y_m: 643.1779947, z_m: 390.1620738, heading_rad: 8.02843329, goal_x_m: 1495.834955, goal_y_m: 1598.868746}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 157}
