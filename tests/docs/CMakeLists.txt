# Documentation pages run as scripts (run_page.py): their commands cannot go stale.
add_test(NAME docs.first_scene
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_page.py
                 ${PROJECT_SOURCE_DIR}/docs/first-scene.md ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_SOURCE_DIR}/first_scene_checks.py)
set_tests_properties(docs.first_scene PROPERTIES TIMEOUT 300)
