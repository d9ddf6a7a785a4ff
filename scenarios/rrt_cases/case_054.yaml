# head-on (case 54, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2189.764864, y_m: 775.966553, z_m: 583.9937046, heading_rad: 2.331960571, goal_x_m: 810.235136, goal_y_m: 2224.033447}
  - {id: 1, x_m: 804.3090842, y_m: 2218.387876, z_m: 584.7207485, heading_rad: 5.473553224, goal_x_m: 2183.838812, goal_y_m: 770.3209818}
planner: {seed: 55}
