# Stabilized ISPH on the unified free-surface/seepage equation.
add_library(isph_schema src/scene_schema.cpp)
target_include_directories(isph_schema PUBLIC include)
target_link_libraries(isph_schema PUBLIC cosim_common)
