# near-thermal (case 77, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 836.2451375, y_m: 752.0498128, z_m: 590.0570792, heading_rad: 0.8449684742, goal_x_m: 2163.754863, goal_y_m: 2247.950187}
  - {id: 1, x_m: 2285.785833, y_m: 881.5013142, z_m: 590.0570792, heading_rad: 2.47476198, goal_x_m: 714.2141668, goal_y_m: 2118.498686}
thermals:
  - {x_m: 1624.984051, y_m: 1600.709328, peak_mps: 3, radius_m: 80}
planner: {seed: 78}
