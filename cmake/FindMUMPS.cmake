# FindMUMPS: Debian's MUMPS ships headers and libraries but no CMake config.
#  - Sequential (libmumps-seq-dev, the default): its own dummy mpi.h (include/mumps_seq) goes
#    ahead of any real MPI header, and it links against the dummy MPI library mpiseq_seq.
#  - MUMPS_PARALLEL (libmumps-dev, the build PETSc links): the real MPI; callers pass a
#    communicator (MPI_COMM_SELF for a one-process factorisation). The two cannot be linked
#    into one program: they define the same symbols.
# Defines the imported target MUMPS::MUMPS (double precision, dmumps_c.h).
find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
if(MUMPS_PARALLEL)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  # (Cache names of their own: a build directory configured without PETSc first keeps the
  # sequential libraries in the others.)
  find_library(DMUMPS_MPI_LIBRARY dmumps)
  find_library(MUMPS_MPI_COMMON_LIBRARY mumps_common)
  find_library(MUMPS_MPI_PORD_LIBRARY pord)
  set(DMUMPS_LIBRARY_USED ${DMUMPS_MPI_LIBRARY})
  set(_required DMUMPS_MPI_LIBRARY MUMPS_INCLUDE_DIR MUMPS_MPI_COMMON_LIBRARY)
else()
  find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATH_SUFFIXES mumps_seq NO_DEFAULT_PATH
    PATHS /usr/include /usr/local/include)
  find_library(DMUMPS_LIBRARY dmumps_seq)
  find_library(MUMPS_COMMON_LIBRARY mumps_common_seq)
  find_library(MUMPS_MPISEQ_LIBRARY mpiseq_seq)
  find_library(MUMPS_PORD_LIBRARY pord_seq)
  set(DMUMPS_LIBRARY_USED ${DMUMPS_LIBRARY})
  set(_required DMUMPS_LIBRARY MUMPS_INCLUDE_DIR MUMPS_SEQ_INCLUDE_DIR MUMPS_COMMON_LIBRARY
    MUMPS_MPISEQ_LIBRARY)
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MUMPS REQUIRED_VARS ${_required})

if(MUMPS_FOUND AND NOT TARGET MUMPS::MUMPS)
  add_library(MUMPS::MUMPS UNKNOWN IMPORTED)
  if(MUMPS_PARALLEL)
    set(_deps ${MUMPS_MPI_COMMON_LIBRARY} MPI::MPI_CXX)
    set(_includes ${MUMPS_INCLUDE_DIR})
    set(_pord ${MUMPS_MPI_PORD_LIBRARY})
  else()
    set(_deps ${MUMPS_COMMON_LIBRARY} ${MUMPS_MPISEQ_LIBRARY})
    set(_includes ${MUMPS_SEQ_INCLUDE_DIR} ${MUMPS_INCLUDE_DIR})
    set(_pord ${MUMPS_PORD_LIBRARY})
  endif()
  if(_pord)
    list(APPEND _deps ${_pord})
  endif()
  set_target_properties(MUMPS::MUMPS PROPERTIES
    IMPORTED_LOCATION "${DMUMPS_LIBRARY_USED}"
    INTERFACE_INCLUDE_DIRECTORIES "${_includes}"
    INTERFACE_LINK_LIBRARIES "${_deps}")
  if(MUMPS_PARALLEL)
    set_property(TARGET MUMPS::MUMPS APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS MEMSHELL_MUMPS_MPI=1)
  endif()
endif()
mark_as_advanced(MUMPS_INCLUDE_DIR MUMPS_SEQ_INCLUDE_DIR DMUMPS_LIBRARY MUMPS_COMMON_LIBRARY
                 MUMPS_MPISEQ_LIBRARY MUMPS_PORD_LIBRARY DMUMPS_MPI_LIBRARY
                 MUMPS_MPI_COMMON_LIBRARY MUMPS_MPI_PORD_LIBRARY)
