# Stabilized ISPH on the unified free-surface/seepage equation: a library (no protocol
# knowledge) and the partner executable `isph`.
add_library(isph_schema src/scene_schema.cpp)
target_include_directories(isph_schema PUBLIC include)
target_link_libraries(isph_schema PUBLIC cosim_common)

add_library(isph_core src/isph_solver.cpp src/pressure_poisson_solver.cpp src/scene_setup.cpp
                      src/particle_shifting.cpp src/wall_faces.cpp src/neighbour_search.cpp
                      src/solid_interaction.cpp src/hypre_amg_pcg.cpp
                      src/probes.cpp)
target_include_directories(isph_core PUBLIC include)
target_link_libraries(isph_core PUBLIC cosim_common Eigen3::Eigen OpenMP::OpenMP_CXX
                      SuiteSparse::cholmod SuiteSparse::umfpack)
# hypre (Debian libhypre-dev, built on MPI) gives the `cg_amg` PPE solver; without it that
# choice is refused with a message saying what to install.
if(HYPRE_FOUND)
  target_compile_definitions(isph_core PRIVATE COSIM_WITH_HYPRE OMPI_SKIP_MPICXX)
  target_link_libraries(isph_core PRIVATE Hypre::hypre MPI::MPI_C)
endif()

add_executable(isph app/isph_main.cpp)
target_link_libraries(isph PRIVATE isph_core isph_schema cosim_protocol)
