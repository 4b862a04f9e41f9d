# The orchestrator `cosim`: launches partners, drives the coupling loop, checkpoints.
add_library(cosim_orchestrator
  src/partner_process.cpp
  src/partner_link.cpp
  src/checkpoint.cpp
  src/reporting.cpp
  src/probe_recorder.cpp
  src/run_folder.cpp
  src/run.cpp)
target_include_directories(cosim_orchestrator PUBLIC include)
target_compile_definitions(cosim_orchestrator PRIVATE COSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(cosim_orchestrator
  PUBLIC cosim_protocol cosim_common isph_schema dem_schema spdlog::spdlog
  PRIVATE hdf5::hdf5)

add_executable(cosim src/main.cpp)
target_compile_definitions(cosim PRIVATE COSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(cosim PRIVATE cosim_orchestrator CLI11::CLI11)
