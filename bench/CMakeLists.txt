file(GLOB FRAGCHECK_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
if(FRAGCHECK_BENCH_SOURCES)
  add_executable(fragcheck_bench ${FRAGCHECK_BENCH_SOURCES})
  fragcheck_expose(fragcheck_bench bench/*.h)
  target_link_libraries(fragcheck_bench PRIVATE fragcheck_engines fragcheck_frontend fragcheck_codegen benchmark::benchmark fragcheck_warnings)
  target_compile_definitions(fragcheck_bench PRIVATE FRAGCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(fragcheck_bench fragcheck-mesa-worker)  # mesa_bench.cpp runs it
  set_target_properties(fragcheck_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
