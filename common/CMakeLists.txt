# What both solvers and the orchestrator share: scene schema and parsing, HDF5 state and frame
# files. Kept small so that either solver stays swappable.
add_library(cosim_common
  src/scene_schema.cpp
  src/scene.cpp
  src/scene_sections.cpp
  src/hdf5_io.cpp
  src/cell_grid.cpp
  src/probes.cpp)
target_include_directories(cosim_common PUBLIC include)
target_link_libraries(cosim_common PUBLIC yaml-cpp Eigen3::Eigen PRIVATE hdf5::hdf5 ZLIB::ZLIB)
