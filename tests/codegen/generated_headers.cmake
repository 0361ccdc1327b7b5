# Headers the codegen tests include, emitted AT BUILD TIME by the fragcheck binary from the
# test shaders (tests/codegen/shaders), with word-level entry tables for the differential
# test. Included from tests/CMakeLists.txt.
set(FRAGCHECK_CODEGEN_TEST_SHADERS float_ops int_ops control data)
set(FRAGCHECK_CODEGEN_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/codegen_generated)
set(FRAGCHECK_CODEGEN_HEADERS)
foreach(name ${FRAGCHECK_CODEGEN_TEST_SHADERS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/codegen/shaders/${name}.frag)
  set(out ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated/${name}.hpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated
    COMMAND $<TARGET_FILE:fragcheck> emit-cpp ${src} -o ${out} --namespace gen_${name} --entry-table
    COMMAND ${CMAKE_COMMAND} -E touch ${out}
    DEPENDS ${src} fragcheck
    COMMENT "fragcheck emit-cpp ${name}.frag")
  list(APPEND FRAGCHECK_CODEGEN_HEADERS ${out})
endforeach()
# The mediump shader under the lower precision policies (docs/precision.md).
foreach(policy fp16 es-min)
  string(REPLACE "-" "_" id ${policy})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/codegen/shaders/mediump_ops.frag)
  set(out ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated/mediump_ops_${id}.hpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated
    COMMAND $<TARGET_FILE:fragcheck> emit-cpp ${src} -o ${out} --namespace gen_mediump_${id} --entry-table
            --precision ${policy}
    COMMAND ${CMAKE_COMMAND} -E touch ${out}
    DEPENDS ${src} fragcheck
    COMMENT "fragcheck emit-cpp mediump_ops.frag --precision ${policy}")
  list(APPEND FRAGCHECK_CODEGEN_HEADERS ${out})
endforeach()
# The whole-precision policy fp64: float registers as doubles, the interface binary32.
foreach(name ${FRAGCHECK_CODEGEN_TEST_SHADERS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/codegen/shaders/${name}.frag)
  set(out ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated/${name}_fp64.hpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FRAGCHECK_CODEGEN_GEN_DIR}/codegen_generated
    COMMAND $<TARGET_FILE:fragcheck> emit-cpp ${src} -o ${out} --namespace gen_${name}_fp64 --entry-table
            --precision fp64
    COMMAND ${CMAKE_COMMAND} -E touch ${out}
    DEPENDS ${src} fragcheck
    COMMENT "fragcheck emit-cpp ${name}.frag --precision fp64")
  list(APPEND FRAGCHECK_CODEGEN_HEADERS ${out})
endforeach()
add_custom_target(fragcheck_codegen_test_headers DEPENDS ${FRAGCHECK_CODEGEN_HEADERS})
add_dependencies(fragcheck_tests fragcheck_codegen_test_headers)
target_include_directories(fragcheck_tests PRIVATE ${FRAGCHECK_CODEGEN_GEN_DIR})

# The emitted code must be warning-free under -Wall -Wextra -Wpedantic, unused parameters
# included (the test binary itself is built with -Wno-unused-parameter).
add_library(fragcheck_codegen_strict_compile OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/codegen/strict_compile.cpp)
target_include_directories(fragcheck_codegen_strict_compile PRIVATE ${FRAGCHECK_CODEGEN_GEN_DIR})
target_link_libraries(fragcheck_codegen_strict_compile PRIVATE glm::glm)
target_compile_options(fragcheck_codegen_strict_compile PRIVATE -Wall -Wextra -Wpedantic -Werror)
add_dependencies(fragcheck_codegen_strict_compile fragcheck_codegen_test_headers)
add_dependencies(fragcheck_tests fragcheck_codegen_strict_compile)

# The binary on a broken shader: file:line diagnostics (the exit code is checked in
# header_emit_test.cpp).
add_test(NAME emit_cpp_broken_shader
  COMMAND $<TARGET_FILE:fragcheck> emit-cpp ${CMAKE_CURRENT_SOURCE_DIR}/codegen/shaders/broken.frag)
set_tests_properties(emit_cpp_broken_shader PROPERTIES
  PASS_REGULAR_EXPRESSION "broken\\.frag:[0-9]+:[0-9]+: error" LABELS unit)
