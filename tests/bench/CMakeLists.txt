find_package(benchmark REQUIRED)
# One benchmark program per file: tests/bench/bench_<name>.cpp -> bench_<name>.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${_benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # memshell_solver, not memshell_scene: the benchmarks need no case files, and the scene
  # stage (edited often) then never rebuilds them. The axisymmetric benchmarks need only
  # their own stage.
  if(name MATCHES "^bench_axisymmetric")
    target_link_libraries(${name} PRIVATE memshell_axisymmetric benchmark::benchmark)
  else()
    target_link_libraries(${name} PRIVATE memshell_solver benchmark::benchmark)
  endif()
  # Test fixtures shared with the suites (tests/physics/loop_patch.h).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
