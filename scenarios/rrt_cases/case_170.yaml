# converging-many (case 170, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 942.2213753, y_m: 881.881116, z_m: 394.3115658, heading_rad: 0.8366674116, goal_x_m: 2057.778625, goal_y_m: 2118.118884}
  - {id: 1, x_m: 1915.502918, y_m: 778.5117646, z_m: 380.068903, heading_rad: 2.093304473, goal_x_m: 1084.497082, goal_y_m: 2221.488235}
  - {id: 2, x_m: 2314.573551, y_m: 1672.214632, z_m: 394.3737276, heading_rad: 3.349941534, goal_x_m: 685.4264494, goal_y_m: 1327.785368}
  - {id: 3, x_m: 1587.931222, y_m: 2327.922731, z_m: 380.8946025, heading_rad: 4.606578596, goal_x_m: 1412.068778, goal_y_m: 672.0772687}
  - {id: 4, x_m: 739.7709334, y_m: 1839.469756, z_m: 388.0822639, heading_rad: 5.863215657, goal_x_m: 2260.229067, goal_y_m: 1160.530244}
planner: {seed: 171}
