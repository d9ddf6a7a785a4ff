# planner: decisions on belief only (points, plans, thermal access, deconfliction).
# It links the belief side of thermals/, never the true field.
soarsim_add_library(NAME planner DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/conflict.cpp
    src/conflict_resolver.cpp
    src/flight_plan.cpp
    src/ground_glide.cpp
    src/cooperative_planner.cpp
    src/deconfliction.cpp
    src/fence_guard.cpp
    src/dubins_glide.cpp
    src/rrt_star.cpp
    src/roundabout.cpp
    src/local_path_planner.cpp
    src/point_assigner.cpp
    src/thermal_access.cpp
    src/mission_planner.cpp
    src/ompl_seed.cpp
    src/paper_rrtstar.cpp
    src/nearest_first.cpp
    src/path_index.cpp
    src/points.cpp
    src/shared_belief.cpp
    src/thermal_manager.cpp
    src/wind_belief.cpp
    src/wind_cost_to_go.cpp
  PUBLIC_DEPS soarsim::thermals soarsim::common
  PRIVATE_DEPS soarsim::ompl)
