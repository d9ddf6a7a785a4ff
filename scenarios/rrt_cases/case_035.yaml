# near-thermal (case 35, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2133.133119, y_m: 2274.042927, z_m: 344.7821236, heading_rad: -2.256390604, goal_x_m: 866.8668806, goal_y_m: 725.9570728}
  - {id: 1, x_m: 685.8819207, y_m: 2080.699365, z_m: 344.7821236, heading_rad: -0.6195874744, goal_x_m: 2314.118079, goal_y_m: 919.3006346}
thermals:
  - {x_m: 1633.884393, y_m: 1317.722749, peak_mps: 3, radius_m: 80}
planner: {seed: 36}
