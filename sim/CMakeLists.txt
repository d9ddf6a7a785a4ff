# sim: the world that runs it all: glider model, autopilot, engine, scenario
# loading (the only YAML reader), HDF5 output; and the soarsim executable.
soarsim_add_library(NAME sim DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/altimeter.cpp
    src/autopilot.cpp
    src/belief_scoring.cpp
    src/conflict_case.cpp
    src/engine.cpp
    src/experiments/conflict_cases.cpp
    src/experiments/deconfliction_benchmark.cpp
    src/experiments/ompl_benchmark_log.cpp
    src/experiments/detection_quality.cpp
    src/experiments/day_scenario.cpp
    src/experiments/real_flights.cpp
    src/experiments/stress.cpp
    src/flight_file.cpp
    src/glider.cpp
    src/glider_integrator.cpp
    src/hdf5_file.cpp
    src/landout_review.cpp
    src/mission_account.cpp
    src/planning_round.cpp
    src/record.cpp
    src/run_log.cpp
    src/run_recorder.cpp
    src/run_digest.cpp
    src/run_file.cpp
    src/run_output.cpp
    src/scenario.cpp
    src/scenario_error.cpp
    src/scenario_schema.cpp
    src/schema.cpp
    src/summary.cpp
    src/sweep.cpp
    src/sweep_table.cpp
    src/thermal_centring.cpp
    src/uav.cpp
    src/yaml_reader.cpp
  PUBLIC_DEPS soarsim::planner soarsim::flightlog soarsim::thermals_truth soarsim::common nlohmann_json::nlohmann_json
  PRIVATE_DEPS SUNDIALS::arkode SUNDIALS::nvecserial yaml-cpp hdf5::hdf5 Threads::Threads)

# The build's identity (git commit, and a hash of uncommitted changes) for run
# files' /meta soarsim_build, refreshed at every build.
set(SOARSIM_BUILD_ID_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/soarsim_build_id.hpp)
add_custom_target(soarsim_build_id
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SOARSIM_BUILD_ID_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/SoarsimBuildId.cmake
  BYPRODUCTS ${SOARSIM_BUILD_ID_HEADER}
  COMMENT "soarsim build id"
  VERBATIM)
add_dependencies(soarsim_sim soarsim_build_id)
target_include_directories(soarsim_sim PRIVATE $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)

add_executable(soarsim
  app/main.cpp
  app/bench_detect_command.cpp
  app/bench_rrt_command.cpp
  app/cli_checks.cpp
  app/digest_command.cpp
  app/field_command.cpp
  app/igc_command.cpp
  app/resolve_command.cpp
  app/run_command.cpp
  app/schema_command.cpp
  app/stress_command.cpp
  app/sweep_command.cpp
  app/table_command.cpp)
find_package(MPI REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
target_link_libraries(soarsim PRIVATE soarsim::sim soarsim::ompl soarsim::options CLI11::CLI11 MPI::MPI_C Threads::Threads)
# We use the C API only; keep OpenMPI's deprecated C++ bindings out of mpi.h.
target_compile_definitions(soarsim PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
# The executable is build/soarsim.
set_target_properties(soarsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
