# Tests mirror the sources: tests/<lib>/<file>_test.cpp tests <lib>/src/<file>.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

# Our main for every test executable: OMPL seeded (and silenced) before any test.
add_library(soarsim_test_main OBJECT support/test_main.cpp)
target_link_libraries(soarsim_test_main PUBLIC GTest::gtest soarsim::planner soarsim::options)
target_include_directories(soarsim_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# soarsim_add_test(NAME name SOURCES ... LIBS ...)
function(soarsim_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} soarsim::options soarsim_test_main)
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${ARG_NAME} PRIVATE
    SOARSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOARSIM_EXE="$<TARGET_FILE:soarsim>")
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SOARSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

soarsim_add_test(NAME common_tests
  SOURCES common/random_test.cpp common/angles_test.cpp common/arc_test.cpp common/statistics_test.cpp
          common/bounded_lines_test.cpp
  LIBS soarsim::common)

soarsim_add_test(NAME thermals_tests
  SOURCES
    thermals/updraft_test.cpp
    thermals/detector_test.cpp
    thermals/pass_estimate_test.cpp
    thermals/ekf_test.cpp
    thermals/centre_track_test.cpp
    thermals/truth/field_test.cpp
    thermals/truth/wind_test.cpp
    thermals/wind_estimator_test.cpp
    thermals/truth/generator_test.cpp
  LIBS soarsim::thermals_truth)

soarsim_add_test(NAME flightlog_tests
  SOURCES
    flightlog/igc_test.cpp
    flightlog/flight_test.cpp
    flightlog/climbs_test.cpp
    flightlog/analysis_test.cpp
    flightlog/segmentation_test.cpp
  LIBS soarsim::flightlog)

soarsim_add_test(NAME planner_tests
  SOURCES
    planner/nearest_first_test.cpp
    planner/mission_planner_test.cpp
    planner/thermal_manager_test.cpp
    planner/point_assigner_test.cpp
    planner/thermal_access_test.cpp
    planner/cooperative_planner_test.cpp
    planner/local_path_planner_test.cpp
    planner/planar_bounds_test.cpp
    planner/ground_glide_test.cpp
    planner/wind_belief_test.cpp
    planner/wind_cost_to_go_test.cpp
    planner/conflict_test.cpp
    planner/conflict_resolver_test.cpp
    planner/path_index_test.cpp
    planner/space_time_check_test.cpp
    planner/deconfliction_test.cpp
    planner/fence_guard_test.cpp
    planner/rrt_star_test.cpp
    planner/roundabout_test.cpp
    planner/dubins_glide_test.cpp
    planner/paper_rrtstar_test.cpp
    planner/ompl_seed_test.cpp
    planner/ordered_neighbours_test.cpp
  LIBS soarsim::planner soarsim::ompl)
# ordered_neighbours.hpp and roundabout.hpp are private to planner/: their tests read them from there.
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

# OMPL seeded too late (after one of its generators exists) is an error: this
# needs a process of its own, with no test main seeding OMPL first.
add_executable(ompl_seed_too_late planner/ompl_seed_too_late.cpp)
target_link_libraries(ompl_seed_too_late PRIVATE soarsim::planner soarsim::ompl soarsim::options)
add_test(NAME OmplSeed.TooLateIsAnError COMMAND ompl_seed_too_late)

soarsim_add_test(NAME sim_tests
  SOURCES
    sim/altimeter_test.cpp
    sim/glider_test.cpp
    sim/glider_integrator_test.cpp
    sim/field_air_test.cpp
    sim/detection_test.cpp
    sim/planning_test.cpp
    sim/uav_test.cpp
    sim/deconfliction_flight_test.cpp
    sim/autopilot_test.cpp
    sim/thermal_centring_test.cpp
    sim/scenario_test.cpp
    sim/conflict_case_test.cpp
    sim/scenario_schema_test.cpp
    sim/engine_test.cpp
    sim/engine_control_test.cpp
    sim/run_file_test.cpp
    sim/replay_page_test.cpp
    sim/run_output_test.cpp
    sim/run_digest_test.cpp
    sim/mission_account_test.cpp
    sim/excursion_review_test.cpp
    sim/landout_review_test.cpp
    sim/schema_test.cpp
    sim/sweep_test.cpp
    sim/sweep_table_test.cpp
    sim/golden_test.cpp
    sim/cli_hostile_test.cpp
    sim/cli_test.cpp
    sim/igc_cli_test.cpp
    sim/experiments/conflict_cases_test.cpp
    sim/experiments/deconfliction_benchmark_test.cpp
    sim/experiments/ompl_benchmark_log_test.cpp
    sim/experiments/detection_quality_test.cpp
    sim/experiments/stress_test.cpp
    sim/experiments/rrt_star_determinism_test.cpp
    sim/experiments/rrt_star_cases_test.cpp
    support/temp_dir.cpp
  LIBS soarsim::sim soarsim::ompl hdf5::hdf5)
add_dependencies(sim_tests soarsim)

add_subdirectory(architecture)
if(SOARSIM_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install, then find_package(soarsim) from another project.
add_test(NAME Install.FindPackageFromAnotherProject
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.FindPackageFromAnotherProject PROPERTIES TIMEOUT 600)

# soarsim view's pages in headless Chromium (skipped, with a message, where it is
# absent). Not in the sanitized build: it tests the page, which that build does
# not change, and its hour of 50 UAVs would take minutes there.
if(NOT SOARSIM_SANITIZE)
  add_test(NAME Viewer.PagesLoadDrawAndReplayInChromium
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.py $<TARGET_FILE:soarsim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Viewer.PagesLoadDrawAndReplayInChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# No function in the project over 60 lines (issue 10); the script names any that is.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Style.NoFunctionOver60Lines
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --limit 60)

# README's result tables are copies of results/ (scripts/update-readme-results.sh).
add_test(NAME Readme.ResultTablesAreTheResultsFiles
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/update-readme-results.sh --check)

# bench-rrt's OMPL benchmark logs read by our reader of the grammar of OMPL's
# ompl_benchmark_statistics.py (which Debian's packages do not ship).
add_test(NAME OmplLog.ReadsAsOmplBenchmarkStatisticsDoes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/experiments/ompl_log_check.py
          $<TARGET_FILE:soarsim> ${PROJECT_SOURCE_DIR})

# The rules of the CI scripts (scripts/bench_compare.py's gate, scripts/results_fresh.py's
# freshness), with Python's unittest on reports and folders made by hand.
foreach(script bench_compare results_fresh)
  add_test(NAME Scripts.${script} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script}_test.py)
endforeach()
