# The C++/GLM header generator (`fragcheck emit-cpp`). The runtime header is embedded as text
# so that every emitted header is self-contained.
set(FRAGCHECK_RUNTIME_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/runtime/glsl_scalar.h)
set(FRAGCHECK_SEMANTICS_HEADER ${CMAKE_SOURCE_DIR}/ir/semantics.h)
set(FRAGCHECK_RUNTIME_TEXT ${CMAKE_CURRENT_BINARY_DIR}/runtime_text.cpp)
add_custom_command(
  OUTPUT ${FRAGCHECK_RUNTIME_TEXT}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${FRAGCHECK_RUNTIME_HEADER} -DSEMANTICS=${FRAGCHECK_SEMANTICS_HEADER}
          -DOUTPUT=${FRAGCHECK_RUNTIME_TEXT} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_runtime.cmake
  DEPENDS ${FRAGCHECK_RUNTIME_HEADER} ${FRAGCHECK_SEMANTICS_HEADER} ${CMAKE_CURRENT_SOURCE_DIR}/embed_runtime.cmake
  COMMENT "Embedding the glsl_scalar runtime")
add_library(fragcheck_codegen_header STATIC
  cpp_types.cpp entry_table.cpp function_emitter.cpp header_emitter.cpp ${FRAGCHECK_RUNTIME_TEXT})
fragcheck_expose(fragcheck_codegen_header codegen/header)
target_link_libraries(fragcheck_codegen_header PUBLIC fragcheck_ir PRIVATE fragcheck_warnings)
