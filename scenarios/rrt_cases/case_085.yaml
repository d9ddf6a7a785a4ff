# crossing (case 85, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2471.773762, y_m: 1264.08528, z_m: 447.7078191, heading_rad: 2.903432904, goal_x_m: 528.2262378, goal_y_m: 1735.91472}
  - {id: 1, x_m: 622.3978482, y_m: 1979.389678, z_m: 448.9055906, heading_rad: 5.78322617, goal_x_m: 2377.602152, goal_y_m: 1020.610322}
planner: {seed: 86}
