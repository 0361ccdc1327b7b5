# The `fragcheck` command line: main.cpp and one file per command. The commands are a library
# as well, so that tests call them without a process.
file(GLOB FRAGCHECK_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
list(FILTER FRAGCHECK_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fragcheck_cli STATIC ${FRAGCHECK_CLI_SOURCES})
fragcheck_expose(fragcheck_cli cli/*.h)
target_link_libraries(fragcheck_cli PUBLIC fragcheck_engines fragcheck_spec_check fragcheck_fuzz_diff fragcheck_conformance fragcheck_conformance_deqp fragcheck_conformance_piglit fragcheck_conformance_texture_cases fragcheck_scene
  fragcheck_compare fragcheck_frontend fragcheck_reference fragcheck_codegen fragcheck_codegen_header fragcheck_base CLI11::CLI11
  PRIVATE fragcheck_warnings)
target_compile_definitions(fragcheck_cli PRIVATE FRAGCHECK_VERSION="${PROJECT_VERSION}")
add_executable(fragcheck main.cpp)
target_link_libraries(fragcheck PRIVATE fragcheck_cli CLI11::CLI11 fragcheck_warnings)
set_target_properties(fragcheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
