# Test file formats behind one interface (test_format.h): each format's folder is a library of
# its own, and fragcheck_conformance lists them (formats.cpp) with what every format shares
# (case results, expected-failure lists, JUnit). cases/ holds the project's own test files.
add_library(fragcheck_conformance_core STATIC case_result.cpp expected_failures.cpp junit.cpp)
fragcheck_expose(fragcheck_conformance_core conformance/case_result.h conformance/test_format.h
                 conformance/expected_failures.h conformance/junit.h)
target_link_libraries(fragcheck_conformance_core PUBLIC fragcheck_base fragcheck_ir PRIVATE fragcheck_warnings)

file(GLOB FRAGCHECK_DEQP_SOURCES CONFIGURE_DEPENDS deqp/*.cpp)
add_library(fragcheck_conformance_deqp STATIC ${FRAGCHECK_DEQP_SOURCES})
fragcheck_expose(fragcheck_conformance_deqp conformance/deqp)
target_link_libraries(fragcheck_conformance_deqp PUBLIC fragcheck_conformance_core
  PRIVATE fragcheck_frontend fragcheck_interp fragcheck_warnings)

file(GLOB FRAGCHECK_PIGLIT_SOURCES CONFIGURE_DEPENDS piglit/*.cpp)
add_library(fragcheck_conformance_piglit STATIC ${FRAGCHECK_PIGLIT_SOURCES})
fragcheck_expose(fragcheck_conformance_piglit conformance/piglit)
target_link_libraries(fragcheck_conformance_piglit PUBLIC fragcheck_conformance_core
  PRIVATE fragcheck_frontend fragcheck_interp fragcheck_texture fragcheck_warnings)

file(GLOB FRAGCHECK_TEXTURE_CASES_SOURCES CONFIGURE_DEPENDS texture_cases/*.cpp)
add_library(fragcheck_conformance_texture_cases STATIC ${FRAGCHECK_TEXTURE_CASES_SOURCES})
fragcheck_expose(fragcheck_conformance_texture_cases conformance/texture_cases)
target_link_libraries(fragcheck_conformance_texture_cases PUBLIC fragcheck_conformance_core fragcheck_engines
  nlohmann_json::nlohmann_json PRIVATE fragcheck_scene fragcheck_compare fragcheck_warnings)

add_library(fragcheck_conformance STATIC formats.cpp)
fragcheck_expose(fragcheck_conformance conformance/formats.h)
target_link_libraries(fragcheck_conformance PUBLIC fragcheck_conformance_core
  PRIVATE fragcheck_conformance_deqp fragcheck_conformance_piglit fragcheck_conformance_texture_cases
  fragcheck_warnings)
