# Wire-compatible SSL messages plus the project's own configuration messages.
file(GLOB SKILLSCOPE_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.proto)

add_library(skillscope_proto STATIC)
add_library(skillscope::proto ALIAS skillscope_proto)
protobuf_generate(TARGET skillscope_proto
  PROTOS ${SKILLSCOPE_PROTO_FILES}
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_sources(skillscope_proto PRIVATE ${SKILLSCOPE_PROTO_FILES})
target_include_directories(skillscope_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(skillscope_proto PUBLIC protobuf::libprotobuf)
