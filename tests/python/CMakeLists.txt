# The pytest suite of the Python package: one ctest entry per test file (so ctest -j runs
# them side by side), each importing the package from the build tree and comparing with the
# executable. Label integration: the package is the stages together.
file(GLOB MEMSHELL_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(f IN LISTS MEMSHELL_PYTEST_FILES)
  get_filename_component(_name ${f} NAME_WE)
  string(REGEX REPLACE "^test_" "" _name ${_name})
  add_test(NAME python.${_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${_name} PROPERTIES
    LABELS integration
    TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${MEMSHELL_PYTHON_DIR};MEMSHELL_EXE=$<TARGET_FILE:memshell>;MEMSHELL_SOURCE_DIR=${PROJECT_SOURCE_DIR};MEMSHELL_BINARY_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg")
endforeach()
