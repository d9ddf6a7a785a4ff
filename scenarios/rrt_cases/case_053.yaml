# near-thermal (case 53, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2012.172927, y_m: 2358.882351, z_m: 415.3765733, heading_rad: -2.108509161, goal_x_m: 987.8270733, goal_y_m: 641.1176489}
  - {id: 1, x_m: 567.3692315, y_m: 1139.167837, z_m: 415.3765733, heading_rad: 0.3691600143, goal_x_m: 2432.630768, goal_y_m: 1860.832163}
thermals:
  - {x_m: 1337.88583, y_m: 1558.250234, peak_mps: 3, radius_m: 80}
planner: {seed: 54}
