# flightlog: real flights. IGC flight-recorder files read and checked, split
# into flights, their circling climbs found, and Algorithm 1 and the estimators
# run along them. Belief side only: it links soarsim::thermals, never the truth.
soarsim_add_library(NAME flightlog DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/analysis.cpp
    src/climbs.cpp
    src/flight.cpp
    src/igc.cpp
  PUBLIC_DEPS soarsim::thermals soarsim::common)
