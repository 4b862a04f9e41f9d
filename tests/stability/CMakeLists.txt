# Hard cases that break naive codes, run to their end with bounds on every step.
include(GoogleTest)
add_executable(stability_tests dam_break_impact_test.cpp bead_column_release_test.cpp
                               coupled_cases_test.cpp fluid_hard_cases_test.cpp)
target_link_libraries(stability_tests PRIVATE isph_core isph_schema dem_core dem_schema GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(stability_tests TEST_PREFIX "stability." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)
