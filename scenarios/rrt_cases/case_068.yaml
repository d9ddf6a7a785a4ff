# near-miss (case 68, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2309.706945, y_m: 913.1655575, z_m: 306.1570587, heading_rad: 2.514448887, goal_x_m: 690.2930548, goal_y_m: 2086.834443}
  - {id: 1, x_m: 1367.522501, y_m: 2511.510348, z_m: 306.1570587, heading_rad: 4.842617734, goal_x_m: 1627.244426, goal_y_m: 528.4459215}
planner: {seed: 69}
