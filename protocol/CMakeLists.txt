# Wire protocol: schema, codec, validation and the ZeroMQ transport. The only component that
# knows about ZeroMQ.
set(PROTO_SRC ${CMAKE_CURRENT_SOURCE_DIR}/cosim.proto)
set(PROTO_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(PROTO_PY ${CMAKE_BINARY_DIR}/python/cosim_proto)
file(MAKE_DIRECTORY ${PROTO_GEN} ${PROTO_PY})
add_custom_command(
  OUTPUT ${PROTO_GEN}/cosim.pb.cc ${PROTO_GEN}/cosim.pb.h ${PROTO_PY}/cosim_pb2.py
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
          --cpp_out=${PROTO_GEN} --python_out=${PROTO_PY} ${PROTO_SRC}
  COMMAND ${CMAKE_COMMAND} -E touch ${PROTO_PY}/__init__.py
  DEPENDS ${PROTO_SRC}
  COMMENT "protoc: C++ and Python bindings of cosim.proto")
add_custom_target(cosim_proto_python ALL DEPENDS ${PROTO_PY}/cosim_pb2.py)

add_library(cosim_protocol
  ${PROTO_GEN}/cosim.pb.cc
  src/codec.cpp
  src/validate.cpp
  src/transport.cpp
  src/partner.cpp
  src/probes.cpp)
target_include_directories(cosim_protocol PUBLIC include ${PROTO_GEN})
target_link_libraries(cosim_protocol PUBLIC protobuf::libprotobuf cppzmq cosim_common)
# Generated code is not ours to keep warning-free.
set_source_files_properties(${PROTO_GEN}/cosim.pb.cc PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter;-w")
