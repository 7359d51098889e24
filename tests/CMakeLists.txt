find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per stage: tests/<stage>/*_test.cpp, linked with that stage's library.
# End-to-end tests find the executable and the source tree through compile definitions.
function(memshell_stage_tests stage dir lib)
  cmake_parse_arguments(ARG "NEEDS_EXE" "" "" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test_${stage} ${_src})
  target_link_libraries(test_${stage} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${stage} PRIVATE
    MEMSHELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MEMSHELL_EXE="$<TARGET_FILE:memshell>")
  if(ARG_NEEDS_EXE)  # only end-to-end suites wait for the executable to link
    add_dependencies(test_${stage} memshell)
  endif()
  gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS ${stage})
endfunction()

memshell_stage_tests(core core memshell_core)
memshell_stage_tests(mesh mesh memshell_mesh)
memshell_stage_tests(mesh_io mesh/io memshell_mesh_io)
memshell_stage_tests(discretisation discretisation memshell_discretisation)
memshell_stage_tests(physics physics memshell_physics)
memshell_stage_tests(assembly assembly memshell_assembly)
memshell_stage_tests(solver solver memshell_solver)
memshell_stage_tests(output output memshell_output)
memshell_stage_tests(model model memshell_model)
memshell_stage_tests(scene scene memshell_scene NEEDS_EXE)
memshell_stage_tests(cli cli memshell_scene NEEDS_EXE)
