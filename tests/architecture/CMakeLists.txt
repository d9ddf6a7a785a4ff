# Truth and belief are kept apart by target dependencies: planner/ links
# soarsim::thermals (models, detection, belief) but not soarsim::thermals_truth,
# whose headers are therefore not on its include path.
foreach(probe planner_reaches_truth planner_reaches_belief)
  add_executable(${probe} EXCLUDE_FROM_ALL ${probe}.cpp)
  target_link_libraries(${probe} PRIVATE soarsim::planner)
endforeach()

add_test(NAME Architecture.PlannerCannotIncludeTheTrueField
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target planner_reaches_truth)
set_tests_properties(Architecture.PlannerCannotIncludeTheTrueField PROPERTIES
  PASS_REGULAR_EXPRESSION "soarsim/thermals/truth/field.hpp: No such file or directory")

add_test(NAME Architecture.PlannerCanIncludeBelief
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target planner_reaches_belief)
# Both build in the same tree: never at the same time.
set_tests_properties(Architecture.PlannerCannotIncludeTheTrueField Architecture.PlannerCanIncludeBelief
  PROPERTIES RESOURCE_LOCK soarsim_build_tree)
