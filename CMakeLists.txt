cmake_minimum_required(VERSION 3.25)
project(memshell VERSION 0.1.0 LANGUAGES CXX)

# memshell: Kirchhoff-Love / Helfrich membrane solver on Loop subdivision surfaces.
# One static library per stage, linked in the direction of flow only (cli -> driver -> scene ->
# model -> measures, scene -> solver -> assembly -> physics -> discretisation -> mesh -> core;
# measures -> discretisation; output reads discretisation and mesh). Each stage compiles against its own include root and
# those of its dependencies, so an include against the flow does not compile.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(MEMSHELL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MEMSHELL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MEMSHELL_FUZZ "Build the libFuzzer targets (tests/fuzz; needs -fsanitize=fuzzer, clang)" OFF)
# The Python package (python/): ON when pybind11 is installed. The interpreter is Debian's
# /usr/bin/python3 unless Python_EXECUTABLE says otherwise (its numpy and pytest are the
# python3-* packages).
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the memshell package")
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
# Off by default in sanitizer and fuzzer builds: an instrumented module cannot be loaded by the
# uninstrumented interpreter (the sanitizer runtime must come first).
set(_memshell_python_default ${pybind11_FOUND})
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize" OR MEMSHELL_FUZZ)
  set(_memshell_python_default OFF)
endif()
option(MEMSHELL_PYTHON "Build the Python package memshell (python/)" ${_memshell_python_default})

# libFuzzer targets (tests/fuzz): every library is compiled with the fuzzer's coverage and
# ASan + UBSan, so this is a build of its own (preset fuzz, tools/fuzz), never the default.
if(MEMSHELL_FUZZ)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
  check_cxx_source_compiles([[
    #include <cstddef>
    #include <cstdint>
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
  ]] MEMSHELL_HAS_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT MEMSHELL_HAS_LIBFUZZER)
    message(FATAL_ERROR "MEMSHELL_FUZZ needs a compiler that links -fsanitize=fuzzer "
                        "(${CMAKE_CXX_COMPILER} does not): configure with clang, e.g. the preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CHOLMOD REQUIRED)
# The distributed backend (solver/petsc_*, docs/parallel.md): ON when Debian's PETSc
# (libpetsc-real-dev, with OpenMPI and MUMPS) is found. Its MUMPS is the MPI build, whose
# symbols (dmumps_c, and the MPI stubs of the sequential build's libmpiseq) clash with the
# sequential MUMPS: a PETSc build links the serial LDL^T to the MPI MUMPS as well, run on
# MPI_COMM_SELF.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc)
endif()
# MPI's C interface from C++ (not the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
set(_memshell_petsc_default OFF)
# Off by default in sanitizer builds: LeakSanitizer reports what OpenMPI keeps until exit.
if(PETSC_FOUND AND MPI_CXX_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(_memshell_petsc_default ON)
endif()
option(MEMSHELL_PETSC "Build the distributed PETSc backend (MPI + MUMPS)" ${_memshell_petsc_default})
if(MEMSHELL_PETSC)
  if(NOT PETSC_FOUND OR NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "MEMSHELL_PETSC needs PETSc and MPI (tools/setup-deps installs libpetsc-real-dev)")
  endif()
  set(MUMPS_PARALLEL ON)
endif()
find_package(MUMPS REQUIRED)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/memshell/version.h)

# Include roots: each stage sees its own headers and those of the stages it depends on,
# nothing else. A stage's root in the build tree holds links to include/memshell/<dir>/*.h
# only (mesh/io's headers are not in mesh's root), and a stage gets its dependencies' roots
# through their PUBLIC usage requirements. An include against the flow then fails to
# compile, also in header-only code; tests/include_flow checks that it does.
# memshell_include_root(NAME DIR OUT): make the root of stage NAME, set OUT to its path.
function(memshell_include_root name dir out)
  set(root ${CMAKE_CURRENT_BINARY_DIR}/include_roots/${name})
  file(GLOB _headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/memshell/${dir}/*.h)
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/memshell/${dir})
  foreach(h IN LISTS _headers)
    get_filename_component(_name ${h} NAME)
    file(CREATE_LINK ${h} ${root}/memshell/${dir}/${_name} SYMBOLIC)
  endforeach()
  set(${out} ${root} PARENT_SCOPE)
endfunction()

# memshell_stage(NAME DIR [DEPS ...]): a static library from src/DIR/*.cpp that exports
# the include root of DIR.
function(memshell_stage name dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  memshell_include_root(${name} ${dir} _root)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  if(NOT _src)  # a stage without sources yet (header-only so far)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${_root})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC ${_root})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

memshell_stage(memshell_core core DEPS Eigen3::Eigen)
# memshell/version.h, generated, for every stage (core is below all of them).
target_include_directories(memshell_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The axisymmetric (1D) shape-equation solver: the independent check of the 3D results.
memshell_stage(memshell_axisymmetric axisymmetric DEPS memshell_core)
memshell_stage(memshell_mesh mesh DEPS memshell_core)
# CGAL and assimp stay in mesh/io: their headers compile slowly, so nothing else sees them.
memshell_stage(memshell_mesh_io mesh/io DEPS memshell_mesh assimp::assimp CGAL::CGAL)
memshell_stage(memshell_discretisation discretisation DEPS memshell_mesh)
memshell_stage(memshell_physics physics DEPS memshell_discretisation)
memshell_stage(memshell_assembly assembly DEPS memshell_physics OpenMP::OpenMP_CXX)
# The assembler threads over element colours. Eigen's own OpenMP products inside a serial
# (small) assembly would split an element's dense products by the thread count, so the
# result would depend on it; elements with many quadrature points (ring quadrature at
# extraordinary vertices) are large enough for Eigen to do so.
target_compile_definitions(memshell_assembly PRIVATE EIGEN_DONT_PARALLELIZE)
memshell_stage(memshell_solver solver DEPS memshell_assembly CHOLMOD::CHOLMOD)
target_include_directories(memshell_solver SYSTEM INTERFACE ${SPECTRA_INCLUDE_DIR})
# MUMPS stays in src/solver (sparse_ldlt.cpp): no public header includes it.
target_link_libraries(memshell_solver PRIVATE MUMPS::MUMPS)
# PETSc and MPI stay in src/solver (petsc_*.cpp, mpi_session.cpp): no public header includes
# them; the stages above ask solver::petsc_available().
if(MEMSHELL_PETSC)
  target_link_libraries(memshell_solver PRIVATE PkgConfig::PETSC MPI::MPI_CXX)
  target_compile_definitions(memshell_solver PRIVATE MEMSHELL_PETSC=1)
endif()
memshell_stage(memshell_output output DEPS memshell_discretisation memshell_mesh_io
  nlohmann_json::nlohmann_json)
# The measures of a converged surface: one file per [[measure]] type (its keys, its
# selector, its evaluation; measure_registry.h) and the paper's shape measures they use
# (tube radius, neck, footprint, ...).
memshell_stage(memshell_measures measures DEPS memshell_discretisation)
# The case model: every case-file section's schema and parser (read by scene and cli); the
# [[measure]] section reads each type as the measures declare it.
memshell_stage(memshell_model model DEPS memshell_mesh memshell_measures tomlplusplus::tomlplusplus)
memshell_stage(memshell_scene scene
  DEPS memshell_model memshell_measures memshell_solver memshell_axisymmetric memshell_output
  memshell_mesh_io)
# The run driver: the paths (load stepping, arc length), the relaxation service and the
# step services (stability check, critical points, recorder, writer, checkpointer).
memshell_stage(memshell_driver driver DEPS memshell_scene)

file(GLOB MEMSHELL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(memshell ${MEMSHELL_CLI_SOURCES})
memshell_include_root(memshell_cli cli MEMSHELL_CLI_ROOT)
target_include_directories(memshell PRIVATE ${MEMSHELL_CLI_ROOT})
target_link_libraries(memshell PRIVATE memshell_driver CLI11::CLI11)

if(MEMSHELL_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "MEMSHELL_PYTHON needs pybind11 (tools/setup-deps installs pybind11-dev)")
  endif()
  add_subdirectory(python)
endif()

if(MEMSHELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MEMSHELL_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(MEMSHELL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
