# Hard cases that break naive codes, run to their end with bounds on every step.
include(GoogleTest)
add_executable(stability_tests dam_break_impact_test.cpp bead_column_release_test.cpp
                               coupled_cases_test.cpp fluid_hard_cases_test.cpp)
target_link_libraries(stability_tests PRIVATE isph_core isph_schema dem_core dem_schema GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(stability_tests TEST_PREFIX "stability." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600)

# Cells of the robustness matrix (bench/robustness/run.py): validation and stability scenes
# without their numerical keys, through cosim, each checked against its bounds.
foreach(cell still_water@2 still_water_disordered@1 isph_dam_break@2 isph_gate_force@1
             isph_porous_seepage@1 coupled_packed_bed@1 isolated_droplets@2)
  add_test(NAME robustness.${cell}
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/robustness/run.py
                   --only ${cell} --check --out ${CMAKE_BINARY_DIR}/robustness)
  set_tests_properties(robustness.${cell} PROPERTIES TIMEOUT 600
                       ENVIRONMENT "COSIM_BIN=${CMAKE_BINARY_DIR}/bin")
endforeach()
