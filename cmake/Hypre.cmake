# hypre (Debian libhypre-dev) has no CMake package files on Debian 12; it is built on MPI, so
# MPI's C bindings come with it. Optional: without it the `cg_amg` PPE solver is refused.
find_path(HYPRE_INCLUDE_DIR HYPRE_parcsr_ls.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE)
find_package(MPI COMPONENTS C QUIET)
if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_C_FOUND)
  set(HYPRE_FOUND TRUE)
  add_library(Hypre::hypre INTERFACE IMPORTED)
  target_include_directories(Hypre::hypre INTERFACE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(Hypre::hypre INTERFACE ${HYPRE_LIBRARY} MPI::MPI_C)
  message(STATUS "hypre: ${HYPRE_LIBRARY} (PPE solver cg_amg available)")
else()
  set(HYPRE_FOUND FALSE)
  message(WARNING "hypre or MPI not found: the cg_amg PPE solver is left out "
                  "(install libhypre-dev; scripts/setup does)")
endif()
