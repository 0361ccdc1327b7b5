# The unit-test example: lighting.hpp is emitted from lighting.glsl AT BUILD TIME by the
# fragcheck binary, and a GoogleTest executable calls its functions with glm values and checks
# them against the analytic Phong reference (reference/phong) and formulas in double.
set(LIGHTING_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/lighting.hpp)
add_custom_command(
  OUTPUT ${LIGHTING_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND $<TARGET_FILE:fragcheck> emit-cpp ${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl -o ${LIGHTING_HEADER}
          --namespace lighting
  COMMAND ${CMAKE_COMMAND} -E touch ${LIGHTING_HEADER}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl fragcheck
  COMMENT "fragcheck emit-cpp lighting.glsl")
add_executable(lighting_unit_test lighting_test.cpp ${LIGHTING_HEADER})
target_include_directories(lighting_unit_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(lighting_unit_test PRIVATE fragcheck_reference GTest::gtest_main glm::glm)
# The emitted header must compile cleanly with the usual warnings, unused parameters included.
target_compile_options(lighting_unit_test PRIVATE -Wall -Wextra -Werror)
add_test(NAME unit_test_lighting COMMAND lighting_unit_test)
set_tests_properties(unit_test_lighting PROPERTIES LABELS unit)
