# python: `import soarsim`, the Python module on pybind11 (Debian's pybind11-dev,
# python3-dev, python3-numpy). The package is soarsim/ (pure Python: the result
# type, re-exports) over the extension soarsim._core (the bindings). In the build
# tree it is build/python/soarsim; `cmake --install` puts it in the Python site
# directory of the prefix (SOARSIM_PYTHON_INSTALL_DIR).
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(soarsim_python
  src/module.cpp
  src/records.cpp
  src/scenario_bindings.cpp
  src/run_bindings.cpp
  src/simulation_bindings.cpp)
set_target_properties(soarsim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/soarsim
  UNITY_BUILD OFF)
target_link_libraries(soarsim_python PRIVATE soarsim::sim soarsim::ompl soarsim::options yaml-cpp Python3::NumPy)
# pybind11's headers are not ours: no -Wshadow or -Wconversion verdicts on them.
target_compile_options(soarsim_python PRIVATE -Wno-shadow -Wno-conversion)

set(SOARSIM_PYTHON_SOURCES __init__.py _core.pyi py.typed)
foreach(f ${SOARSIM_PYTHON_SOURCES})
  configure_file(soarsim/${f} ${CMAKE_CURRENT_BINARY_DIR}/soarsim/${f} COPYONLY)
endforeach()

# Python's site directory for the prefix: where Debian's python3 looks under it
# (lib/python3.X/dist-packages, on sys.path for /usr and /usr/local alike), or
# the interpreter's own scheme elsewhere.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sys, sysconfig; v = '%d.%d' % sys.version_info[:2]; debian = any(p.endswith('dist-packages') for p in sys.path); print('lib/python' + v + '/dist-packages' if debian else sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE soarsim_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SOARSIM_PYTHON_INSTALL_DIR ${soarsim_site} CACHE STRING
  "Where cmake --install puts the soarsim Python package, relative to the prefix")
install(TARGETS soarsim_python LIBRARY DESTINATION ${SOARSIM_PYTHON_INSTALL_DIR}/soarsim)
install(FILES soarsim/__init__.py soarsim/_core.pyi soarsim/py.typed
  DESTINATION ${SOARSIM_PYTHON_INSTALL_DIR}/soarsim)
