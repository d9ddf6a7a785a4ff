# near-thermal (case 113, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2495.852184, y_m: 1590.985862, z_m: 564.8501323, heading_rad: -3.050480785, goal_x_m: 504.1478157, goal_y_m: 1409.014138}
  - {id: 1, x_m: 1068.59005, y_m: 2402.156004, z_m: 564.8501323, heading_rad: -1.124741265, goal_x_m: 1931.40995, goal_y_m: 597.8439964}
thermals:
  - {x_m: 1460.763388, y_m: 1318.988509, peak_mps: 3, radius_m: 80}
planner: {seed: 114}
