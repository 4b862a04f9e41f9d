include(GoogleTest)
add_executable(dem_validation dem/impact_test.cpp dem/incline_test.cpp dem/energy_test.cpp)
target_link_libraries(dem_validation PRIVATE dem_core GTest::gtest_main)
gtest_discover_tests(dem_validation TEST_PREFIX "validation.dem." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)
