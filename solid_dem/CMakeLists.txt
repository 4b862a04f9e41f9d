# Soft-sphere DEM.
add_library(dem_schema src/scene_schema.cpp)
target_include_directories(dem_schema PUBLIC include)
target_link_libraries(dem_schema PUBLIC cosim_common)
