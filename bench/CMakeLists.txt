# Benchmarks: built with the project, run by hand (bench/*/run.sh); never part of ctest.
add_executable(dem_settling dem_settling/dem_settling.cpp)
target_link_libraries(dem_settling PRIVATE dem_core CLI11::CLI11)
set_target_properties(dem_settling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_executable(dem_pile dem_pile/dem_pile.cpp)
target_link_libraries(dem_pile PRIVATE dem_core dem_schema CLI11::CLI11)
set_target_properties(dem_pile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
