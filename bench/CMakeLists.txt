# Google Benchmark executables (never timed unit tests). Run, for example:
#   build/bench/soarsim_bench --benchmark_filter=Engine
find_package(benchmark REQUIRED)

add_executable(soarsim_bench
  bench_main.cpp
  deconfliction_bench.cpp
  engine_bench.cpp
  field_bench.cpp
  flightlog_bench.cpp
  planner_bench.cpp
  sweep_bench.cpp)
target_link_libraries(soarsim_bench PRIVATE soarsim::sim soarsim::thermals_truth soarsim::options
  benchmark::benchmark)
target_compile_definitions(soarsim_bench PRIVATE SOARSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
