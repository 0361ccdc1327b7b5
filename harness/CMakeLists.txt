file(GLOB FRAGCHECK_HARNESS_SOURCES CONFIGURE_DEPENDS *.cpp)
list(FILTER FRAGCHECK_HARNESS_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fragcheck_harness STATIC ${FRAGCHECK_HARNESS_SOURCES})
target_link_libraries(fragcheck_harness PUBLIC fragcheck_codegen fragcheck_codegen_header fragcheck_conformance fragcheck_frontend fragcheck_interp fragcheck_reference fragcheck_mesh fragcheck_compare fragcheck_scene
  PkgConfig::OIIO nlohmann_json::nlohmann_json PRIVATE fragcheck_warnings)
add_executable(fragcheck main.cpp)
target_link_libraries(fragcheck PRIVATE fragcheck_harness CLI11::CLI11 fragcheck_warnings)
set_target_properties(fragcheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
