# converging-many (case 150, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 587.9182941, y_m: 1541.337936, z_m: 327.0091507, heading_rad: 6.237893679, goal_x_m: 2412.081706, goal_y_m: 1458.662064}
  - {id: 1, x_m: 1008.159445, y_m: 730.7830402, z_m: 336.9910957, heading_rad: 7.28509123, goal_x_m: 1991.840555, goal_y_m: 2269.21696}
  - {id: 2, x_m: 1920.241151, y_m: 689.4451046, z_m: 331.1124041, heading_rad: 8.332288781, goal_x_m: 1079.758849, goal_y_m: 2310.554895}
  - {id: 3, x_m: 2412.081706, y_m: 1458.662064, z_m: 333.2465785, heading_rad: 9.379486332, goal_x_m: 587.9182941, goal_y_m: 1541.337936}
  - {id: 4, x_m: 1991.840555, y_m: 2269.21696, z_m: 332.8190316, heading_rad: 10.42668388, goal_x_m: 1008.159445, goal_y_m: 730.7830402}
  - {id: 5, x_m: 1079.758849, y_m: 2310.554895, z_m: 339.2657196, heading_rad: 11.47388143, goal_x_m: 1920.241151, goal_y_m: 689.4451046}
planner: {seed: 151}
