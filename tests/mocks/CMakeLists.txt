# Mock partners: speak the real protocol with closed-form physics, for integration and fault
# tests. They are built beside cosim so that scenes can name them by bare name.
foreach(mock mock_fluid mock_solid)
  add_executable(${mock} ${mock}.cpp)
  target_link_libraries(${mock} PRIVATE cosim_protocol cosim_common isph_schema dem_schema)
endforeach()
# The Python mock runs from the build tree, next to the generated bindings.
configure_file(mock_fluid.py ${CMAKE_BINARY_DIR}/bin/mock_fluid.py COPYONLY)
