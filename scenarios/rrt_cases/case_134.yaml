# committed-traffic (case 134, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 1270.883489, y_m: 2473.399006, z_m: 278.5248291, heading_rad: -1.339626374, goal_x_m: 1729.116511, goal_y_m: 526.6009942}
  - {id: 1, x_m: 771.5699883, y_m: 814.8797784, z_m: 279.6264172, heading_rad: 0.7547687282, goal_x_m: 2228.430012, goal_y_m: 2185.120222}
traffic:
  - {id: 100, x_m: 615.560626, y_m: 1527.559326, z_m: 287.3420195, heading_rad: 0.05518337843, goal_x_m: 2580.346205, goal_y_m: 1636.093023}
planner: {seed: 135}
