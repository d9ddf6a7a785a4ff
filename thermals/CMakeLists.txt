# thermals: the atmosphere and what a glider can learn about it, as two targets
# so that the compiler keeps truth and belief apart:
#   soarsim::thermals        updraft models, detection and estimation (belief side);
#                            planner/ links this one only.
#   soarsim::thermals_truth  the true field and its generator; only sim/ links it,
#                            and its headers are not on planner/'s include path.
soarsim_add_library(NAME thermals DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/centre_track.cpp
    src/detector.cpp
    src/ekf.cpp
    src/pass_estimate.cpp
    src/updraft.cpp
    src/wind_estimator.cpp
  PUBLIC_DEPS soarsim::common)

soarsim_add_library(NAME thermals_truth DIR ${CMAKE_CURRENT_SOURCE_DIR}/truth
  SOURCES
    truth/src/field.cpp
    truth/src/generator.cpp
    truth/src/wind.cpp
  PUBLIC_DEPS soarsim::thermals soarsim::common)
