file(GLOB_RECURSE FRAGCHECK_TEST_SOURCES CONFIGURE_DEPENDS */*_test.cpp support/*.cpp)
add_executable(fragcheck_tests ${FRAGCHECK_TEST_SOURCES})
fragcheck_expose(fragcheck_tests tests/support tests/texture/*.h)
target_link_libraries(fragcheck_tests PRIVATE fragcheck_cli fragcheck_mesh fragcheck_reference fragcheck_codegen
  fragcheck_codegen_header fragcheck_frontend fragcheck_interp fragcheck_texture fragcheck_ir fragcheck_base
  fragcheck_engines fragcheck_scene fragcheck_compare fragcheck_conformance_deqp fragcheck_conformance_piglit
  fragcheck_conformance_texture_cases GTest::gtest_main GTest::gmock fragcheck_warnings)
target_compile_definitions(fragcheck_tests PRIVATE
  FRAGCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FRAGCHECK_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
target_compile_definitions(fragcheck_tests PRIVATE FRAGCHECK_MESA_WORKER="$<TARGET_FILE:fragcheck-mesa-worker>"
  FRAGCHECK_EXE="$<TARGET_FILE:fragcheck>")
add_dependencies(fragcheck_tests fragcheck-mesa-worker fragcheck)
add_subdirectory(layering)
include(codegen/generated_headers.cmake)  # headers emitted by `fragcheck emit-cpp` at build time
# One ctest test per GoogleTest suite (register_suites.cmake.in says why); run a single test
# with `build/tests/fragcheck_tests --gtest_filter=Suite.Name`.
set(FRAGCHECK_TESTS_EXE "$<TARGET_FILE:fragcheck_tests>")
set(FRAGCHECK_TEST_TMP "${CMAKE_CURRENT_BINARY_DIR}/tmp")
configure_file(register_suites.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/register_suites.cmake.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/register_suites.cmake
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/register_suites.cmake.gen)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/register_suites.cmake)

# The external suites (../shared/conformance), each against its list of expected failures.
foreach(suite deqp_gles2 deqp_gles3 piglit)
  add_test(NAME conformance_${suite}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_suite.sh $<TARGET_FILE:fragcheck>
            ${CMAKE_SOURCE_DIR}/../shared ${suite}
            ${CMAKE_CURRENT_SOURCE_DIR}/conformance/expected/${suite}.txt)
  set_tests_properties(conformance_${suite} PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance TIMEOUT 1200)
endforeach()

# The project's own texture conformance set (conformance/cases/texture, docs/texture-conformance.md):
# interp vs the exact reference sampler and vs softpipe; the table lands in the build directory.
add_test(NAME texture_conformance
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_texture_set.sh $<TARGET_FILE:fragcheck>
          ${CMAKE_SOURCE_DIR}/conformance/cases/texture ${CMAKE_BINARY_DIR}/texture-conformance.md)
set_tests_properties(texture_conformance PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance TIMEOUT 300)

# The cpp engine (compiled C++ kernels, docs/codegen.md) against the interpreter: every case of a
# fixed subset of each external suite must get the same outcome on both and meet the same
# expected-failure list. `make differential` runs every file (compiling ~8800 programs cold
# takes far longer than `make test` may). Objects are cached in the build directory.
add_test(NAME differential_cpp
  COMMAND ${CMAKE_COMMAND} -E env FRAGCHECK_CACHE_DIR=${CMAKE_BINARY_DIR}/codegen-cache
          ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_differential.sh $<TARGET_FILE:fragcheck>
          ${CMAKE_SOURCE_DIR}/../shared all ${CMAKE_CURRENT_SOURCE_DIR}/conformance/expected subset)
set_tests_properties(differential_cpp PROPERTIES SKIP_RETURN_CODE 77 LABELS "conformance;differential" TIMEOUT 1500)

# ir/walk.h makes a statement kind without a handler a compile error: tests/ir/walk_missing_kind.cpp
# leaves one out per case and must fail with walk.h's message; case 0 handles every kind and must
# compile, so that the failing cases fail for that reason alone.
foreach(walk_case 0 1 2 3)
  add_test(NAME walk_missing_kind_${walk_case}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${CMAKE_BINARY_DIR}/include/fragcheck_ir
            -I${CMAKE_BINARY_DIR}/include/fragcheck_base -DFRAGCHECK_WALK_CASE=${walk_case}
            ${CMAKE_CURRENT_SOURCE_DIR}/ir/walk_missing_kind.cpp)
  if(walk_case EQUAL 0)
    set_tests_properties(walk_missing_kind_${walk_case} PROPERTIES LABELS unit)
  else()
    set_tests_properties(walk_missing_kind_${walk_case} PROPERTIES LABELS unit
      PASS_REGULAR_EXPRESSION "needs a handler for every statement kind")
  endif()
endforeach()

# The Debian package (cmake/fragcheck_install.cmake), unpacked and used from outside the build
# tree: --version, a cpp-engine render and a find_package consumer (tests/package).
add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.sh ${CMAKE_BINARY_DIR}
         ${CMAKE_SOURCE_DIR})
set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 600 RESOURCE_LOCK build_tree)

# The project's own varying cases (conformance/cases/varyings): matrix arrays compared with ==.
add_test(NAME conformance_varyings
  COMMAND $<TARGET_FILE:fragcheck> test ${CMAKE_SOURCE_DIR}/conformance/cases/varyings/mat2_arrays.shader_test)
set_tests_properties(conformance_varyings PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
# The literal and side-effect siblings of issue 15's wrong results, written from the specs.
add_test(NAME conformance_literals_side_effects
  COMMAND $<TARGET_FILE:fragcheck> test ${CMAKE_SOURCE_DIR}/conformance/cases/literals/es3_literals.shader_test
          ${CMAKE_SOURCE_DIR}/conformance/cases/side_effects/es1_side_effects.shader_test
          ${CMAKE_SOURCE_DIR}/conformance/cases/side_effects/es3_side_effects.shader_test)
set_tests_properties(conformance_literals_side_effects PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "3 passed, 0 failed")

# `fragcheck stability` names the guilty place of each stiff example (examples/stability,
# docs/precision.md): the mediump varying for the world offset, the normal's normalize for the
# 10,000 shininess.
add_test(NAME stability_world_offset
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/world_offset/scene.json
          --precisions fp16 --top 1)
set_tests_properties(stability_world_offset PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "not safe at fp16.*phong_mediump\\.frag:12: the reads of input 'v_worldpos'")
add_test(NAME stability_shininess
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/shininess/scene.json
          --precisions es-min --top 1)
set_tests_properties(stability_shininess PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "not safe at es-min.*phong_mediump\\.frag:16:22: vec3 n = normalize\\(v_normal\\)")
add_test(NAME stability_texcoords
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/texcoords/scene.json
          --precisions fp16 --top 1)
set_tests_properties(stability_texcoords PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "not safe at fp16.*tiles\\.frag:11:28: vec2 uv = v_uv \\* u_tiles \\+ u_origin")
# fp32 against fp64: the world transform in the vertex shader, not the fragment shader, is
# where a world offset of 3000 costs binary32 its accuracy.
add_test(NAME stability_world_offset_fp32
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/world_offset/scene.json
          --precisions fp32 --top 1)
set_tests_properties(stability_world_offset_fp32 PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "against fp64.*fp32: every covered pixel within 1 step\\(s\\): safe at fp32.*all else binary64.*phong\\.vert:18:35: gl_Position = u_view_projection \\* world")
# The stiff-case generators (scene/load_stiff.cpp): a light 10^5 away overflows binary16 in
# the light direction; a world scaled by 10^-38 overflows binary32 in normalize(v_normal) (the
# normal matrix scales by 10^38); a grazing light and view stay within a step; a world offset
# of 10^6 breaks binary32 itself.
add_test(NAME stability_light_distance
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/light_distance/scene.json
          --precisions fp16 --top 1)
set_tests_properties(stability_light_distance PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "not safe at fp16.*NaN channel.*phong_mediump\\.frag:16:34: vec3 l = normalize\\(u_light_pos - v_worldpos\\)")
add_test(NAME stability_denormal
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/denormal/scene.json
          --precisions fp32 --top 3)
set_tests_properties(stability_denormal PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "not safe at fp32.*phong\\.frag:20:22: vec3 n = normalize\\(v_normal\\): RMSE [0-9.]+ alone, 100% of the fp32 error")
add_test(NAME stability_grazing
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/grazing/scene.json
          --precisions fp16 --top 0 --sweep stiff.light_angle=0,89,89.99)
set_tests_properties(stability_grazing PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "safe at fp16.*sweep of stiff.light_angle.*\n0 +fp16.*\n89 +fp16.*\n89.99 +fp16 +[0-9.e-]+ +0.00%")
add_test(NAME stability_world_offset_sweep
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/world_offset/scene.json
          --precisions fp32 --top 0 --sweep stiff.world_offset[0]=0,1e6)
set_tests_properties(stability_world_offset_sweep PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\n0 +fp32 +[0-9.e-]+ +0.00%.*\n1e\\+06 +fp32 +[0-9.e-]+ +[1-9][0-9]*\\.[0-9]+%")
add_test(NAME stability_sweep
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/shininess/scene.json
          --precisions fp16 --top 0 --sweep material.shininess=8,512,10000)
set_tests_properties(stability_sweep PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "sweep of material.shininess.*\n8 +fp16.*\n512 +fp16.*\n10000 +fp16")
add_test(NAME stability_bad_sweep
  COMMAND $<TARGET_FILE:fragcheck> stability ${CMAKE_SOURCE_DIR}/examples/stability/shininess/scene.json
          --sweep material.no_such_field=1)
set_tests_properties(stability_bad_sweep PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "scene.json: error: --sweep: the scene has no numeric field 'material.no_such_field'")

# compare --tolerance spec (docs/precision.md, "Judging against the spec"): on each bundled
# example every engine gets a verdict, and the interpreter and both Mesa drivers are conformant.
foreach(example phong gouraud seed textured-sphere)
  add_test(NAME spec_bounds_${example}
    COMMAND $<TARGET_FILE:fragcheck> compare ${CMAKE_SOURCE_DIR}/examples/${example}/scene.json --tolerance spec
            --engines interp,mesa-llvmpipe,mesa-softpipe)
  set_tests_properties(spec_bounds_${example} PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "interp +[0-9]+ .* conformant\n.*mesa-llvmpipe +[0-9]+ .* conformant\n.*mesa-softpipe +[0-9]+ .* conformant"
    FAIL_REGULAR_EXPRESSION "NON-CONFORMANT|no verdict")
endforeach()

# Fuzz inputs replayed without libFuzzer (fuzz/CMakeLists.txt): the committed seeds and every
# input a fuzzing run found a bug with (fuzz/regressions/<target>).
foreach(name IN LISTS FRAGCHECK_FUZZ_NAMES)
  add_test(NAME fuzz_replay_${name}
    COMMAND fragcheck_fuzz_replay_${name} ${CMAKE_SOURCE_DIR}/fuzz/corpus/${name} ${CMAKE_SOURCE_DIR}/fuzz/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS unit TIMEOUT 300)
  add_dependencies(fragcheck_tests fragcheck_fuzz_replay_${name})
endforeach()

# fragcheck fuzz-diff (docs/robustness.md, "Random differential testing"): a short run against
# softpipe finds nothing (the 10,000-program campaign is `make fuzz-diff`).
add_test(NAME fuzz_diff_softpipe
  COMMAND $<TARGET_FILE:fragcheck> fuzz-diff --count 12 --seed 1000 --engines interp,mesa-softpipe
          --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz-diff)
set_tests_properties(fuzz_diff_softpipe PROPERTIES LABELS unit TIMEOUT 300
  PASS_REGULAR_EXPRESSION "12 program\\(s\\) from seed 1000 on interp,mesa-softpipe: [0-9]+ judged against the spec's bounds, 0 disagreement")
