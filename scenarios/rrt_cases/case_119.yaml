# near-thermal (case 119, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 939.8466182, y_m: 2328.388912, z_m: 428.4545654, heading_rad: -0.9762253816, goal_x_m: 2060.153382, goal_y_m: 671.6110884}
  - {id: 1, x_m: 1255.199164, y_m: 530.4266142, z_m: 428.4545654, heading_rad: 1.323482053, goal_x_m: 1744.800836, goal_y_m: 2469.573386}
thermals:
  - {x_m: 1460.313022, y_m: 1373.035475, peak_mps: 3, radius_m: 80}
planner: {seed: 120}
