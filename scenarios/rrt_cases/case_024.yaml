# head-on (case 24, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2414.862632, y_m: 1096.234764, z_m: 524.8684443, heading_rad: 2.725963898, goal_x_m: 585.1373685, goal_y_m: 1903.765236}
  - {id: 1, x_m: 588.5805258, y_m: 1911.566838, z_m: 528.4698885, heading_rad: 5.867556551, goal_x_m: 2418.305789, goal_y_m: 1104.036367}
planner: {seed: 25}
