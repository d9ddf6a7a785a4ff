# The Python module's tests (pytest, Debian's python3-pytest), one CTest test per
# file, against the module in the build tree.
set(soarsim_python_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  PYTHONDONTWRITEBYTECODE=1
  SOARSIM_EXE=$<TARGET_FILE:soarsim>
  SOARSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  SOARSIM_BUILD_DIR=${PROJECT_BINARY_DIR}
  SOARSIM_PYTHON_INSTALL_DIR=${SOARSIM_PYTHON_INSTALL_DIR})
foreach(name scenario run sweep field_map resolve simulation stubs install example)
  add_test(NAME Python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES ENVIRONMENT "${soarsim_python_env}" TIMEOUT 600)
endforeach()
