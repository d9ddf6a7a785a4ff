# low-altitude (case 137, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1245.231718, y_m: 1191.628272, z_m: 145.230977, heading_rad: 0.8802989488, goal_x_m: 1632.561545, goal_y_m: 1660.452598}
  - {id: 1, x_m: 1758.65889, y_m: 1805.157414, z_m: 144.2889836, heading_rad: 4.021891602, goal_x_m: 1375.08291, goal_y_m: 1340.876748}
planner: {seed: 138}
