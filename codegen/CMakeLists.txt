# The C++ batch engine (docs/codegen.md): emitter, host compiler driver, kernel provider.
# The emitted code includes codegen/runtime/fragcheck_lanes.h, interp/stage_kernel.h and
# ir/semantics.h from this source tree, and the host compiler defaults to the one CMake found.
file(GLOB FRAGCHECK_CODEGEN_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_codegen STATIC ${FRAGCHECK_CODEGEN_SOURCES})
fragcheck_expose(fragcheck_codegen codegen/*.h codegen/runtime)
target_link_libraries(fragcheck_codegen PUBLIC fragcheck_interp fragcheck_ir ${CMAKE_DL_LIBS} PRIVATE fragcheck_warnings)
target_compile_definitions(fragcheck_codegen PRIVATE
  FRAGCHECK_HOST_CXX="${CMAKE_CXX_COMPILER}"
  FRAGCHECK_CODEGEN_INCLUDE="${CMAKE_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/header/CMakeLists.txt)
  add_subdirectory(header)
endif()
