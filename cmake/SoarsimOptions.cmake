# Compiler settings shared by every soarsim target, carried by the INTERFACE
# target soarsim_options so that they apply to libraries, tests and benchmarks alike.
add_library(soarsim_options INTERFACE)
add_library(soarsim::options ALIAS soarsim_options)

target_compile_options(soarsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Determinism: never fuse a*b+c differently from one build to another.
  -ffp-contract=off
  # Position-independent code (for the Python module) without interposable calls.
  $<$<BOOL:${CMAKE_POSITION_INDEPENDENT_CODE}>:-fno-semantic-interposition>)

if(SOARSIM_SANITIZE)
  # -O1 and line tables only (after the build type's flags, so they win): what
  # AddressSanitizer's authors recommend, and a build 2.5 times faster than -O2 -g.
  # float-cast-overflow is not in GCC's "undefined": a double too large for the
  # integer it is cast to has no defined result either.
  target_compile_options(soarsim_options INTERFACE
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
    -fno-omit-frame-pointer -O1 -g1)
  target_link_options(soarsim_options INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

# Adds a soarsim library from <dir>/include and <dir>/src/*.cpp.
#   soarsim_add_library(NAME name DIR dir PUBLIC_DEPS ... PRIVATE_DEPS ...)
function(soarsim_add_library)
  cmake_parse_arguments(ARG "" "NAME;DIR" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(soarsim_${ARG_NAME} ${ARG_SOURCES})
  add_library(soarsim::${ARG_NAME} ALIAS soarsim_${ARG_NAME})
  set_target_properties(soarsim_${ARG_NAME} PROPERTIES EXPORT_NAME ${ARG_NAME})
  target_include_directories(soarsim_${ARG_NAME} PUBLIC
    $<BUILD_INTERFACE:${ARG_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(soarsim_${ARG_NAME}
    PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE soarsim::options ${ARG_PRIVATE_DEPS})
  install(DIRECTORY ${ARG_DIR}/include/ DESTINATION include)
  set_property(GLOBAL APPEND PROPERTY SOARSIM_INSTALLED_TARGETS soarsim_${ARG_NAME})
endfunction()
