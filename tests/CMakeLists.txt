include(GoogleTest)
file(GLOB_RECURSE FRAGCHECK_TEST_SOURCES CONFIGURE_DEPENDS */*_test.cpp)
add_executable(fragcheck_tests ${FRAGCHECK_TEST_SOURCES})
target_link_libraries(fragcheck_tests PRIVATE fragcheck_harness GTest::gtest_main GTest::gmock fragcheck_warnings)
target_compile_definitions(fragcheck_tests PRIVATE
  FRAGCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FRAGCHECK_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(fragcheck_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
