# Fuzz targets (docs/robustness.md, "Fuzzing"). Each fuzz_<name>.cpp defines the libFuzzer entry
# point. In every build, fragcheck_fuzz_replay_<name> links it with replay_main.cpp, and ctest
# replays the committed inputs (corpus/<name>, regressions/<name>) through it, so a crash the
# fuzzer found stays a test of the normal suite. With FRAGCHECK_FUZZ (the `fuzz` preset:
# clang, ASan + UBSan, `make fuzz`), fuzz_<name> links libFuzzer's driver instead.
file(GLOB FRAGCHECK_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
list(REMOVE_ITEM FRAGCHECK_FUZZ_TARGETS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_input.cpp)
add_library(fragcheck_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(fragcheck_fuzz_input PRIVATE fragcheck_warnings)
if(FRAGCHECK_FUZZ)
  add_custom_target(fuzz_targets)
endif()
set(FRAGCHECK_FUZZ_NAMES "")
foreach(source IN LISTS FRAGCHECK_FUZZ_TARGETS)
  get_filename_component(target ${source} NAME_WE)
  string(REPLACE "fuzz_" "" name ${target})
  list(APPEND FRAGCHECK_FUZZ_NAMES ${name})
  set(libs fragcheck_fuzz_input fragcheck_cli fragcheck_engines fragcheck_scene fragcheck_mesh fragcheck_frontend
      fragcheck_interp fragcheck_reference fragcheck_conformance_deqp fragcheck_conformance_piglit fragcheck_base)
  add_executable(fragcheck_fuzz_replay_${name} ${source} replay_main.cpp)
  target_link_libraries(fragcheck_fuzz_replay_${name} PRIVATE ${libs} fragcheck_warnings)
  target_compile_definitions(fragcheck_fuzz_replay_${name} PRIVATE FRAGCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(FRAGCHECK_FUZZ)
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${libs} fragcheck_warnings)
    target_compile_definitions(${target} PRIVATE FRAGCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_targets ${target})
  endif()
endforeach()
set(FRAGCHECK_FUZZ_NAMES ${FRAGCHECK_FUZZ_NAMES} PARENT_SCOPE)
