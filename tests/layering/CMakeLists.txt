# The layering is enforced by the build (cmake/fragcheck_layers.cmake): each probe below is a
# one-line source that includes a header its library may not use, compiled with exactly the
# include paths that library's own files and users get. Building it must fail with the
# compiler's "No such file or directory" for that header; the control probes include what the
# library may use and must build, so a failure above is the layering and not a broken probe.
# Label "layering"; each builds a target of this tree, so they take turns (RESOURCE_LOCK).
set(FRAGCHECK_FORBIDDEN_INCLUDES
  "fragcheck_ir|interp/executor.h"                  # the IR knows no evaluator
  "fragcheck_texture|interp/renderer.h"             # texture units know no renderer
  "fragcheck_interp|frontend/frontend.h"            # the interpreter never sees GLSL
  "fragcheck_codegen|frontend/frontend.h"           # codegen starts from the IR
  "fragcheck_codegen_header|frontend/frontend.h"
  "fragcheck_reference|ir/module.h"                 # oracles share nothing with what they check
  "fragcheck_reference|interp/renderer.h"
  "fragcheck_mesh|scene/scene.h"                    # meshes know no scene files
  "fragcheck_scene|engines/engine.h"                # scenes know no engines
  "fragcheck_compare|scene/scene.h"                 # comparisons know images only
  "fragcheck_engines|cli/commands.h"                # engines know no command line
  "fragcheck_engines|conformance/formats.h"
  "fragcheck_conformance_deqp|conformance/piglit/parser.h"  # formats do not use each other
  "fragcheck_conformance_core|conformance/deqp/parser.h"
)
set(FRAGCHECK_ALLOWED_INCLUDES
  "fragcheck_interp|ir/module.h"
  "fragcheck_interp|texture/sample.h"
  "fragcheck_engines|scene/prepared_scene.h"
)
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probes)
set(n 0)
foreach(kind forbidden allowed)
  if(kind STREQUAL "forbidden")
    set(list ${FRAGCHECK_FORBIDDEN_INCLUDES})
  else()
    set(list ${FRAGCHECK_ALLOWED_INCLUDES})
  endif()
  foreach(entry IN LISTS list)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 lib)
    list(GET parts 1 header)
    math(EXPR n "${n} + 1")
    set(probe layering_probe_${n})
    file(WRITE ${probe_dir}/${probe}.cpp "// ${kind}: ${lib} including ${header}\n#include \"${header}\"\n")
    add_library(${probe} OBJECT EXCLUDE_FROM_ALL ${probe_dir}/${probe}.cpp)
    target_link_libraries(${probe} PRIVATE ${lib})
    string(REPLACE "/" "_" test_header "${header}")
    set(test_name "layering_${kind}_${lib}_${test_header}")
    add_test(NAME ${test_name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${probe})
    set_tests_properties(${test_name} PROPERTIES LABELS layering RESOURCE_LOCK build_tree TIMEOUT 300)
    if(kind STREQUAL "forbidden")
      string(REPLACE "." "\\." header_re "${header}")
      set_tests_properties(${test_name} PROPERTIES PASS_REGULAR_EXPRESSION "${header_re}: No such file or directory")
    endif()
  endforeach()
endforeach()
