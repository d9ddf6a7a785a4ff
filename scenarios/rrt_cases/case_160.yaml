# converging-many (case 160, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 1026.931681, y_m: 669.4120265, z_m: 560.4687858, heading_rad: 1.053061204, goal_x_m: 1973.068319, goal_y_m: 2330.587974}
  - {id: 1, x_m: 2143.749954, y_m: 793.419493, z_m: 566.3580331, heading_rad: 2.309698266, goal_x_m: 856.2500456, goal_y_m: 2206.580507}
  - {id: 2, x_m: 2370.927672, y_m: 1893.897204, z_m: 563.2415987, heading_rad: 3.566335327, goal_x_m: 629.0723285, goal_y_m: 1106.102796}
  - {id: 3, x_m: 1394.512948, y_m: 2450.022367, z_m: 563.8332869, heading_rad: 4.822972389, goal_x_m: 1605.487052, goal_y_m: 549.9776326}
  - {id: 4, x_m: 563.8777452, y_m: 1693.248909, z_m: 550.9974551, heading_rad: 6.07960945, goal_x_m: 2436.122255, goal_y_m: 1306.751091}
planner: {seed: 161}
