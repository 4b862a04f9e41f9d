# Soft-sphere DEM: a library (no protocol knowledge) and the partner executable `dem`.
add_library(dem_schema src/scene_schema.cpp)
target_include_directories(dem_schema PUBLIC include)
target_link_libraries(dem_schema PUBLIC cosim_common)

add_library(dem_core src/dem_solver.cpp src/scene_setup.cpp src/probes.cpp)
target_include_directories(dem_core PUBLIC include)
target_link_libraries(dem_core PUBLIC cosim_common Eigen3::Eigen OpenMP::OpenMP_CXX)

add_executable(dem app/dem_main.cpp)
target_link_libraries(dem PRIVATE dem_core dem_schema cosim_protocol)
