# Validation against analytic solutions and experiments; each test runs a scene of
# configs/validation/ and states its tolerance.
include(GoogleTest)
add_executable(dem_validation dem/impact_test.cpp dem/incline_test.cpp dem/energy_test.cpp
                              dem/pile_test.cpp)
target_link_libraries(dem_validation PRIVATE dem_core dem_schema GTest::gtest_main)
target_compile_definitions(dem_validation PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dem_validation TEST_PREFIX "validation.dem." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)

add_executable(fluid_validation fluid/fluid_validation_test.cpp)
target_link_libraries(fluid_validation PRIVATE isph_core isph_schema GTest::gtest_main)
target_compile_definitions(fluid_validation PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fluid_validation TEST_PREFIX "validation.fluid." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)

add_executable(coupled_validation coupled/momentum_balance_test.cpp coupled/packed_bed_test.cpp
                                  coupled/settling_test.cpp)
target_link_libraries(coupled_validation PRIVATE isph_core isph_schema dem_core dem_schema
                      GTest::gtest_main)
target_compile_definitions(coupled_validation PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(coupled_validation TEST_PREFIX "validation.coupled." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)

# Coupled cases with the real processes (cosim + isph + dem).
foreach(case glass_bead_dam_break glass_bead_dam_break_conservative)
  add_test(NAME validation.coupled.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/coupled/cases.py
                   ${CMAKE_BINARY_DIR}/bin ${case})
  set_tests_properties(validation.coupled.${case} PROPERTIES TIMEOUT 900)
endforeach()
