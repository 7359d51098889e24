# The Python package `memshell`: pybind11 bindings (python/src/*.cpp) over the stage
# libraries, built as memshell/_core next to the package's Python files
# (python/memshell/*.py) in ${CMAKE_BINARY_DIR}/python, so that
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import memshell"
# imports the build tree. The bindings only convert types and release the GIL; every
# computation is the stages' own.

file(GLOB MEMSHELL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(memshell_python MODULE NO_EXTRAS ${MEMSHELL_PYTHON_SOURCES})
target_link_libraries(memshell_python PRIVATE memshell_driver)
target_include_directories(memshell_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(MEMSHELL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set_target_properties(memshell_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MEMSHELL_PYTHON_DIR}/memshell)

# The package's Python files are copied (not linked) so that `pip install` of the build tree
# and the tests see the same files; a change to them is copied on the next build.
file(GLOB MEMSHELL_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/memshell/*.py)
set(_copied "")
foreach(f IN LISTS MEMSHELL_PYTHON_FILES)
  get_filename_component(_name ${f} NAME)
  set(_out ${MEMSHELL_PYTHON_DIR}/memshell/${_name})
  add_custom_command(OUTPUT ${_out} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${_out}
                     DEPENDS ${f} COMMENT "python/memshell/${_name}")
  list(APPEND _copied ${_out})
endforeach()
add_custom_target(memshell_python_files ALL DEPENDS ${_copied})
add_dependencies(memshell_python memshell_python_files)
