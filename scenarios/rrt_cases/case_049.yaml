# crossing (case 49, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1031.241312, y_m: 2383.326266, z_m: 397.6671452, heading_rad: -1.082911344, goal_x_m: 1968.758688, goal_y_m: 616.6737339}
  - {id: 1, x_m: 969.3963577, y_m: 652.3799349, z_m: 391.0808494, heading_rad: 1.011483759, goal_x_m: 2030.603642, goal_y_m: 2347.620065}
planner: {seed: 50}
