# common: the small foundation below thermals/: ids, angles, random streams.
soarsim_add_library(NAME common DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES src/random.cpp
  PUBLIC_DEPS Eigen3::Eigen)
