# converging (case 34, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 872.9872336, y_m: 2098.227453, z_m: 550.3443328, heading_rad: 5.521276431, goal_x_m: 2127.012766, goal_y_m: 901.772547}
  - {id: 1, x_m: 737.2942821, y_m: 1088.537872, z_m: 547.6578456, heading_rad: 6.777913492, goal_x_m: 2262.705718, goal_y_m: 1911.462128}
  - {id: 2, x_m: 1655.634709, y_m: 647.474967, z_m: 556.6758707, heading_rad: 8.034550554, goal_x_m: 1344.365291, goal_y_m: 2352.525033}
  - {id: 3, x_m: 2358.893258, y_m: 1384.572681, z_m: 540.7010918, heading_rad: 9.291187615, goal_x_m: 641.106742, goal_y_m: 1615.427319}
  - {id: 4, x_m: 1875.190517, y_m: 2281.187027, z_m: 554.3187286, heading_rad: 10.54782468, goal_x_m: 1124.809483, goal_y_m: 718.8129733}
planner: {seed: 35}
