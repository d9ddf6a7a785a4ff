# shared-thermal (case 126, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 1281.472713, y_m: 2306.222197, z_m: 406.6466412, heading_rad: 4.977080091, goal_x_m: 1531.279738, goal_y_m: 1428.210751}
  - {id: 1, x_m: 693.777803, y_m: 1281.472713, z_m: 399.4559203, heading_rad: 6.547876418, goal_x_m: 1583.831155, goal_y_m: 1529.744193}
  - {id: 2, x_m: 1718.527287, y_m: 693.777803, z_m: 397.0911244, heading_rad: 8.118672745, goal_x_m: 1476.348628, goal_y_m: 1566.258632}
  - {id: 3, x_m: 2306.222197, y_m: 1718.527287, z_m: 409.4690957, heading_rad: 9.689469071, goal_x_m: 1410.493316, goal_y_m: 1486.850155}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 127}
