# altitude-offset (case 63, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1731.411233, y_m: 2472.856023, z_m: 255.1195183, heading_rad: -1.804324368, goal_x_m: 1268.588767, goal_y_m: 527.1439771}
  - {id: 1, x_m: 690.0762303, y_m: 2086.535154, z_m: 275.7779623, heading_rad: -0.6267741905, goal_x_m: 2309.92377, goal_y_m: 913.4648456}
planner: {seed: 64}
