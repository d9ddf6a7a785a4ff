# altitude-offset (case 87, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 677.6290899, y_m: 931.0482568, z_m: 483.5600848, heading_rad: 0.605230616, goal_x_m: 2322.37091, goal_y_m: 2068.951743}
  - {id: 1, x_m: 2279.639757, y_m: 873.7717272, z_m: 492.4738711, heading_rad: 2.464886679, goal_x_m: 720.3602433, goal_y_m: 2126.228273}
planner: {seed: 88}
