# common: the small foundation below thermals/: ids, angles, random streams, statistics.
soarsim_add_library(NAME common DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES src/random.cpp src/statistics.cpp
  PUBLIC_DEPS Eigen3::Eigen)
