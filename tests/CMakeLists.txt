find_package(GTest REQUIRED)
include(GoogleTest)

# Test labels: `unit` (one stage's code on small inputs), `integration` (stages together:
# case files, runs, the executable), `validation` (physics against theory or the paper's
# cases; the slow ones). tools/test runs them all; tools/test --quick leaves out validation.
#
# memshell_test_program(NAME LABEL LIB SOURCES... [NEEDS_EXE]): one GoogleTest program whose
# tests carry LABEL. End-to-end tests find the executable and the source tree through
# compile definitions.
# In a build with the PETSc backend every program's main holds MPI and PETSc (mpi_main.cpp).
if(MEMSHELL_PETSC)
  add_library(memshell_test_main STATIC mpi_main.cpp)
  target_link_libraries(memshell_test_main PUBLIC memshell_solver GTest::gtest)
  set(MEMSHELL_TEST_MAIN memshell_test_main)
else()
  set(MEMSHELL_TEST_MAIN GTest::gtest_main)
endif()
set(MEMSHELL_VALIDATION_RECORDS ${PROJECT_BINARY_DIR}/validation/records.jsonl)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/validation)
function(memshell_test_program name label lib)
  cmake_parse_arguments(ARG "NEEDS_EXE" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest ${MEMSHELL_TEST_MAIN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MEMSHELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MEMSHELL_EXE="$<TARGET_FILE:memshell>")
  if(ARG_NEEDS_EXE)  # only end-to-end suites wait for the executable to link
    add_dependencies(${name} memshell)
  endif()
  # Verified numbers go to MEMSHELL_VALIDATION_RECORD (tests/support/validation_record.h);
  # validation_report_current (tests/docs) compares them with docs/validation.md after the
  # validation tests, the cleanup of their fixture.
  set(_fixture "")
  if(label STREQUAL "validation")
    set(_fixture FIXTURES_REQUIRED validation_records)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS ${label}
    ENVIRONMENT MEMSHELL_VALIDATION_RECORD=${MEMSHELL_VALIDATION_RECORDS} ${_fixture})
endfunction()

# memshell_stage_tests(STAGE DIR LIB LABEL [UNIT files...] [VALIDATION files...] [NEEDS_EXE]):
# the tests of one stage, tests/DIR/*_test.cpp. The files named under UNIT or VALIDATION
# (names without directory) go into test_STAGE_unit / test_STAGE_validation with that
# label; the others into test_STAGE with LABEL.
function(memshell_stage_tests stage dir lib label)
  cmake_parse_arguments(ARG "NEEDS_EXE" "" "UNIT;VALIDATION" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  # Test helpers with a source file (tests/DIR/*.cpp that are not tests) join every program.
  file(GLOB _helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(REMOVE_ITEM _helpers ${_src})
  set(_unit "")
  set(_validation "")
  foreach(f IN LISTS ARG_UNIT ARG_VALIDATION)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${f})
      message(FATAL_ERROR "memshell_stage_tests(${stage}): no test file ${dir}/${f}")
    endif()
  endforeach()
  foreach(f IN LISTS ARG_UNIT)
    list(APPEND _unit ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${f})
  endforeach()
  foreach(f IN LISTS ARG_VALIDATION)
    list(APPEND _validation ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${f})
  endforeach()
  list(REMOVE_ITEM _src ${_unit} ${_validation})
  set(_exe "")
  if(ARG_NEEDS_EXE)
    set(_exe NEEDS_EXE)
  endif()
  foreach(group IN ITEMS main unit validation)
    if(group STREQUAL "main")
      set(_name test_${stage})
      set(_label ${label})
      set(_files ${_src})
    else()
      set(_name test_${stage}_${group})
      set(_label ${group})
      set(_files ${_${group}})
    endif()
    if(_files)
      memshell_test_program(${_name} ${_label} ${lib} SOURCES ${_files} ${_helpers} ${_exe})
    endif()
  endforeach()
endfunction()

memshell_stage_tests(core core memshell_core unit)
memshell_stage_tests(axisymmetric axisymmetric memshell_axisymmetric unit
  VALIDATION cross_check_test.cpp budding_branch_test.cpp)
# The 1D solver against the 3D runs of the same case files (run_case, axisymmetric_case).
target_link_libraries(test_axisymmetric_validation PRIVATE memshell_driver)
memshell_stage_tests(mesh mesh memshell_mesh unit)
memshell_stage_tests(mesh_io mesh/io memshell_mesh_io unit)
memshell_stage_tests(discretisation discretisation memshell_discretisation unit)
memshell_stage_tests(physics physics memshell_physics unit)
memshell_stage_tests(assembly assembly memshell_assembly unit)
memshell_stage_tests(solver solver memshell_solver unit)
memshell_stage_tests(output output memshell_output unit)
memshell_stage_tests(model model memshell_model unit)
memshell_stage_tests(measures measures memshell_measures unit)
memshell_stage_tests(scene scene memshell_driver integration NEEDS_EXE
  UNIT coat_coordinate_test.cpp region_selector_test.cpp scene_parameters_test.cpp
  VALIDATION helfrich_validation_test.cpp arc_length_case_test.cpp budding_test.cpp
    budding_snap_arc_test.cpp
    branch_switch_arc_test.cpp tube_pulling_test.cpp tube_constriction_test.cpp
    vesicle_pear_test.cpp piezo_footprint_test.cpp stability_test.cpp sliding_rim_test.cpp)
memshell_stage_tests(driver driver memshell_driver unit)
memshell_stage_tests(cli cli memshell_driver integration NEEDS_EXE
  VALIDATION phase_diagram_cli_test.cpp study_cli_test.cpp axisymmetric_budding_cli_test.cpp)

# Functions under 120 lines and files under 600 in src/ (declarative key tables excepted:
# the allow-list in the script); the scanner's own samples first, so the check can fail.
find_program(MEMSHELL_PYTHON3_LENGTHS python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME function_lengths_scanner
  COMMAND ${MEMSHELL_PYTHON3_LENGTHS} ${PROJECT_SOURCE_DIR}/tools/function-lengths --self-test)
add_test(NAME function_lengths
  COMMAND ${MEMSHELL_PYTHON3_LENGTHS} ${PROJECT_SOURCE_DIR}/tools/function-lengths
          --root ${PROJECT_SOURCE_DIR})
set_tests_properties(function_lengths_scanner function_lengths PROPERTIES LABELS unit)

# The one-way flow at compile time: probes built by ctest through the build tool, with the
# include path of the stage they pretend to be part of. The downward include must compile
# (so the probe itself is sound); the upward ones must fail for the missing header.
function(memshell_include_flow_probe name lib source)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/include_flow/${source})
  target_link_libraries(${name} PRIVATE ${lib})
  add_test(NAME include_flow.${name}
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${name})
  set_tests_properties(include_flow.${name} PROPERTIES LABELS unit)
endfunction()
memshell_include_flow_probe(physics_includes_discretisation memshell_physics
  physics_includes_discretisation.cpp)
memshell_include_flow_probe(physics_includes_assembly memshell_physics
  physics_includes_assembly.cpp)
set_tests_properties(include_flow.physics_includes_assembly PROPERTIES
  PASS_REGULAR_EXPRESSION "memshell/assembly/state.h: No such file or directory")
memshell_include_flow_probe(model_includes_scene memshell_model model_includes_scene.cpp)
set_tests_properties(include_flow.model_includes_scene PROPERTIES
  PASS_REGULAR_EXPRESSION "memshell/scene/case.h: No such file or directory")
memshell_include_flow_probe(measures_includes_model memshell_measures
  measures_includes_model.cpp)
set_tests_properties(include_flow.measures_includes_model PROPERTIES
  PASS_REGULAR_EXPRESSION "memshell/model/measure_section.h: No such file or directory")
memshell_include_flow_probe(scene_includes_driver memshell_scene scene_includes_driver.cpp)
set_tests_properties(include_flow.scene_includes_driver PROPERTIES
  PASS_REGULAR_EXPRESSION "memshell/driver/run_case.h: No such file or directory")

# The distributed backend (docs/parallel.md): the PETSc LDL^T's unit tests on two processes,
# and whole runs on one and two processes against the serial backend (energies to 1e-10,
# Newton iterations, inertia; only rank 0 writes). One thread per process.
if(MEMSHELL_PETSC)
  find_program(MEMSHELL_PYTHON3_PARALLEL python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  set(_mpi_env "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  add_test(NAME parallel.petsc_ldlt_on_two_processes
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -n 2 $<TARGET_FILE:test_solver>
            --gtest_filter=PetscLdlt.*)
  set_tests_properties(parallel.petsc_ldlt_on_two_processes PROPERTIES LABELS unit
    ENVIRONMENT "${_mpi_env}" TIMEOUT 300)
  set(_compare ${MEMSHELL_PYTHON3_PARALLEL} ${CMAKE_CURRENT_SOURCE_DIR}/parallel/backend_compare.py
    $<TARGET_FILE:memshell> ${MPIEXEC_EXECUTABLE})
  # With the stabilisation: the mesh gauge's bordered systems are factorised serially on
  # every rank (docs/parallel.md), so the default scheme on these closed surfaces would not
  # exercise the distributed factorisation.
  add_test(NAME parallel.sphere_relax_matches_serial
    COMMAND ${_compare} ${PROJECT_SOURCE_DIR}/cases/sphere_relax.toml --set mesh.level=2
            --set solver.update="full")
  add_test(NAME parallel.pressure_buckling_matches_serial
    COMMAND ${_compare} ${PROJECT_SOURCE_DIR}/cases/sphere_pressure_buckling.toml
            --set solver.update="full")
  # The relaxed sphere (about 10 s) is the quick set's check of the backend; the buckling
  # case (its bifurcation located on one and two processes, about 20 s) is validation.
  set_tests_properties(parallel.sphere_relax_matches_serial PROPERTIES LABELS integration
    TIMEOUT 1800)
  set_tests_properties(parallel.pressure_buckling_matches_serial PROPERTIES LABELS validation
    TIMEOUT 1800)
endif()

add_subdirectory(docs)  # scripts that check the docs and the product text

# The fuzz corpus (tests/fuzz/corpus, written by tools/make-fuzz-corpus): each bad input must
# give its exit code and name its key, flag or element, within 10 s and 2 GiB.
add_test(NAME fuzz_corpus
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_corpus.py
                 $<TARGET_FILE:memshell> ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(fuzz_corpus PROPERTIES LABELS integration TIMEOUT 1800)

# The Python package's pytest suite (tests/python), when it is built.
if(MEMSHELL_PYTHON)
  add_subdirectory(python)
endif()
