cmake_minimum_required(VERSION 3.22)
# C is needed by FindHDF5 (models.md §6).
project(soarsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Unity builds: each target's sources compiled sixteen to a unit, so that the
# heavy headers (Eigen, OMPL, HDF5, GoogleTest) are parsed once per sixteen files;
# the libraries build from clean in less than half the time. -DCMAKE_UNITY_BUILD=OFF builds file by
# file. (A helper in an anonymous namespace is then visible to its batch: two
# files may not define the same name in one.)
set(CMAKE_UNITY_BUILD ON CACHE BOOL "Build each target in batches of sources")
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16 CACHE STRING "Sources per unity batch")

option(SOARSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOARSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SOARSIM_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(SOARSIM_PYTHON "Build the Python module (import soarsim) on pybind11" ON)
if(SOARSIM_PYTHON AND SOARSIM_SANITIZE)
  # A sanitized extension needs the sanitizer runtime preloaded into Python.
  message(STATUS "soarsim: no Python module in a sanitized build")
  set(SOARSIM_PYTHON OFF)
endif()
if(SOARSIM_PYTHON)
  # The module links the static libraries into a shared object: position-
  # independent code, without the cost of symbol interposition.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/SoarsimOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED CONFIG)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(Threads REQUIRED)
include(cmake/FindOmplTarget.cmake)
# Debian's python3 (where python3-numpy, -h5py and -pytest are), not another
# python3 that comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(SOARSIM_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
endif()

# Layers, one direction: common <- thermals <- planner <- sim, and
# thermals <- flightlog <- sim (real flights read like a UAV's own altitude).
add_subdirectory(common)
add_subdirectory(thermals)
add_subdirectory(planner)
add_subdirectory(flightlog)
add_subdirectory(sim)
if(SOARSIM_PYTHON)
  add_subdirectory(python)
endif()

if(SOARSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SOARSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/SoarsimInstall.cmake)
