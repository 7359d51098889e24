# FindMUMPS: Debian's sequential MUMPS (libmumps-seq-dev) ships headers and libraries but no
# CMake config. The sequential build needs its own dummy mpi.h (include/mumps_seq) ahead of
# any real MPI header, and links against the dummy MPI library mpiseq_seq.
# Defines the imported target MUMPS::MUMPS (double precision, dmumps_c.h).
find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATH_SUFFIXES mumps_seq NO_DEFAULT_PATH
  PATHS /usr/include /usr/local/include)
find_library(DMUMPS_LIBRARY dmumps_seq)
find_library(MUMPS_COMMON_LIBRARY mumps_common_seq)
find_library(MUMPS_MPISEQ_LIBRARY mpiseq_seq)
find_library(MUMPS_PORD_LIBRARY pord_seq)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MUMPS
  REQUIRED_VARS DMUMPS_LIBRARY MUMPS_INCLUDE_DIR MUMPS_SEQ_INCLUDE_DIR MUMPS_COMMON_LIBRARY
                MUMPS_MPISEQ_LIBRARY)

if(MUMPS_FOUND AND NOT TARGET MUMPS::MUMPS)
  add_library(MUMPS::MUMPS UNKNOWN IMPORTED)
  set(_deps ${MUMPS_COMMON_LIBRARY} ${MUMPS_MPISEQ_LIBRARY})
  if(MUMPS_PORD_LIBRARY)
    list(APPEND _deps ${MUMPS_PORD_LIBRARY})
  endif()
  set_target_properties(MUMPS::MUMPS PROPERTIES
    IMPORTED_LOCATION "${DMUMPS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUMPS_SEQ_INCLUDE_DIR};${MUMPS_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_deps}")
endif()
mark_as_advanced(MUMPS_INCLUDE_DIR MUMPS_SEQ_INCLUDE_DIR DMUMPS_LIBRARY MUMPS_COMMON_LIBRARY
                 MUMPS_MPISEQ_LIBRARY MUMPS_PORD_LIBRARY)
