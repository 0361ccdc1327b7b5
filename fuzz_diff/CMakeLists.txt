# Random differential testing (`fragcheck fuzz-diff`, docs/robustness.md): the shader
# generator, the reducer, and one differential run (every engine judged against the spec's
# bounds).
file(GLOB FRAGCHECK_FUZZ_DIFF_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_fuzz_diff STATIC ${FRAGCHECK_FUZZ_DIFF_SOURCES})
fragcheck_expose(fragcheck_fuzz_diff fuzz_diff)
target_link_libraries(fragcheck_fuzz_diff PUBLIC fragcheck_engines fragcheck_spec_check fragcheck_scene fragcheck_base
  nlohmann_json::nlohmann_json PRIVATE fragcheck_warnings)
