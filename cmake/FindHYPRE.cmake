# hypre (Lawrence Livermore's scalable linear solvers), for the FVM's
# structured-grid solvers (src/fvm/hypre_struct_solver.*). Debian's
# libhypre-dev ships neither a CMake package nor a pkg-config file: its headers
# lie in <include>/hypre and its library is libHYPRE, built against OpenMPI.
# Gives the imported target HYPRE::HYPRE (with MPI::MPI_CXX: hypre calls MPI)
# and HYPRE_VERSION. Installed beside ladenConfig.cmake, so
# find_package(laden) finds hypre the same way.
find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE)
if(HYPRE_INCLUDE_DIR AND EXISTS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h")
  file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" version_line REGEX "#define HYPRE_RELEASE_VERSION ")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" HYPRE_VERSION "${version_line}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HYPRE REQUIRED_VARS HYPRE_LIBRARY HYPRE_INCLUDE_DIR VERSION_VAR HYPRE_VERSION)
if(HYPRE_FOUND AND NOT TARGET HYPRE::HYPRE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(HYPRE::HYPRE UNKNOWN IMPORTED)
  set_target_properties(HYPRE::HYPRE PROPERTIES IMPORTED_LOCATION "${HYPRE_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
                                                INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
