include(GoogleTest)
add_executable(protocol_tests protocol/codec_test.cpp protocol/validate_test.cpp protocol/transport_test.cpp)
target_link_libraries(protocol_tests PRIVATE cosim_protocol GTest::gtest_main)
gtest_discover_tests(protocol_tests TEST_PREFIX "protocol." DISCOVERY_TIMEOUT 30)

add_executable(io_tests common/hdf5_io_test.cpp common/cell_grid_test.cpp)
target_link_libraries(io_tests PRIVATE cosim_common hdf5::hdf5 GTest::gtest_main)
gtest_discover_tests(io_tests TEST_PREFIX "io." DISCOVERY_TIMEOUT 30)

add_executable(scene_tests common/scene_test.cpp common/probes_test.cpp)
target_link_libraries(scene_tests PRIVATE cosim_orchestrator GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_tests TEST_PREFIX "scene." DISCOVERY_TIMEOUT 30)

add_executable(dem_tests dem/dem_solver_test.cpp dem/term_evaluations_test.cpp dem/contact_history_test.cpp
                         dem/fixed_particles_test.cpp dem/wall_force_test.cpp)
target_link_libraries(dem_tests PRIVATE dem_core dem_schema GTest::gtest_main)
gtest_discover_tests(dem_tests TEST_PREFIX "dem." DISCOVERY_TIMEOUT 30)

add_executable(isph_tests isph/kernel_test.cpp isph/solid_interaction_test.cpp isph/term_times_test.cpp
                          isph/scene_setup_test.cpp isph/pressure_poisson_solver_test.cpp
                          isph/boundary_pressure_test.cpp isph/wall_force_test.cpp
                          isph/particle_shifting_test.cpp isph/porous_zones_test.cpp
                          isph/checkpoint_order_test.cpp isph/probes_test.cpp)
target_link_libraries(isph_tests PRIVATE isph_core isph_schema GTest::gtest_main)
gtest_discover_tests(isph_tests TEST_PREFIX "isph." DISCOVERY_TIMEOUT 30)
