# near-thermal (case 101, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2466.267421, y_m: 1757.540813, z_m: 462.4370891, heading_rad: -2.881116354, goal_x_m: 533.7325787, goal_y_m: 1242.459187}
  - {id: 1, x_m: 725.9490407, y_m: 2133.123299, z_m: 462.4370891, heading_rad: -0.6855815908, goal_x_m: 2274.050959, goal_y_m: 866.8767005}
thermals:
  - {x_m: 1676.634622, y_m: 1423.881592, peak_mps: 3, radius_m: 80}
planner: {seed: 102}
