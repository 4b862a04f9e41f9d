# Debian 12 ships SuiteSparse 5.x without CMake package files: locate CHOLMOD and UMFPACK
# directly and expose them as imported targets.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
endforeach()
add_library(SuiteSparse::cholmod INTERFACE IMPORTED)
target_include_directories(SuiteSparse::cholmod INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::cholmod INTERFACE
  ${SUITESPARSE_cholmod_LIBRARY} ${SUITESPARSE_amd_LIBRARY} ${SUITESPARSE_colamd_LIBRARY}
  ${SUITESPARSE_camd_LIBRARY} ${SUITESPARSE_ccolamd_LIBRARY}
  ${SUITESPARSE_suitesparseconfig_LIBRARY})
add_library(SuiteSparse::umfpack INTERFACE IMPORTED)
target_include_directories(SuiteSparse::umfpack INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::umfpack INTERFACE
  ${SUITESPARSE_umfpack_LIBRARY} SuiteSparse::cholmod)
