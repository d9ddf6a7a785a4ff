# crossing (case 7, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2107.276509, y_m: 2294.490555, z_m: 557.5694014, heading_rad: -2.223424437, goal_x_m: 892.7234909, goal_y_m: 705.5094453}
  - {id: 1, x_m: 889.7557807, y_m: 2292.213351, z_m: 556.2908202, heading_rad: -0.9144274978, goal_x_m: 2110.244219, goal_y_m: 707.7866494}
planner: {seed: 8}
