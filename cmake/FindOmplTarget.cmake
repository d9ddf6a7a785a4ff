# OMPL 1.5.2 from Debian: its CMake config sets OMPL_INCLUDE_DIRS and
# OMPL_LIBRARIES only, and the latter names libraries libompl-dev does not install
# (models.md §6). Build an interface target, soarsim::ompl, from what is there
# (absolute paths, so that the installed package finds the same files).
find_package(ompl REQUIRED)
find_library(SOARSIM_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
add_library(soarsim_ompl INTERFACE)
add_library(soarsim::ompl ALIAS soarsim_ompl)
set_target_properties(soarsim_ompl PROPERTIES EXPORT_NAME ompl)
target_include_directories(soarsim_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(soarsim_ompl INTERFACE ${SOARSIM_OMPL_LIBRARY}
  ${Boost_SERIALIZATION_LIBRARY_RELEASE} ${Boost_FILESYSTEM_LIBRARY_RELEASE}
  ${Boost_SYSTEM_LIBRARY_RELEASE})
set_property(GLOBAL APPEND PROPERTY SOARSIM_INSTALLED_TARGETS soarsim_ompl)
