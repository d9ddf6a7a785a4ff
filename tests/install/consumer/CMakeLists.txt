# A project outside soarsim that uses the installed package.
cmake_minimum_required(VERSION 3.22)
project(soarsim_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(soarsim 0.1 REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE soarsim::sim)
