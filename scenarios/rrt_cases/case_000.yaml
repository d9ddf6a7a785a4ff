# head-on (case 0, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1182.618712, y_m: 2448.298011, z_m: 489.5027849, heading_rad: -1.247829606, goal_x_m: 1817.381288, goal_y_m: 551.7019889}
  - {id: 1, x_m: 1813.458796, y_m: 550.389189, z_m: 486.2538604, heading_rad: 1.893763047, goal_x_m: 1178.69622, goal_y_m: 2446.985211}
planner: {seed: 1}
