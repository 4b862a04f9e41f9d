set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_subdirectory(mocks)
add_subdirectory(unit)
add_subdirectory(integration)
