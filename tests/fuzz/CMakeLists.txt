# Seeded fuzzers of the protocol (scripts/fuzz SECONDS runs them; ctest's fuzz.* for 30 s each).
add_executable(envelope_fuzz envelope_fuzz.cpp)
target_link_libraries(envelope_fuzz PRIVATE cosim_protocol)
add_executable(partner_fuzz partner_fuzz.cpp)
target_link_libraries(partner_fuzz PRIVATE cosim_protocol)

add_test(NAME fuzz.envelope
         COMMAND envelope_fuzz --seconds 20 --seed 1 --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                 --save ${CMAKE_BINARY_DIR}/fuzz_findings)
foreach(partner isph dem)
  set(role fluid)
  if(partner STREQUAL dem)
    set(role solid)
  endif()
  add_test(NAME fuzz.${partner}
           COMMAND partner_fuzz --partner $<TARGET_FILE:${partner}> --role ${role}
                   --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${partner}.yaml --seconds 20
                   --seed 1 --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                   --save ${CMAKE_BINARY_DIR}/fuzz_findings)
endforeach()
