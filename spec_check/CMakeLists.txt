# Judging engines against the GLSL ES precision tables: interval evaluation of fragcheck's IR
# per pixel (bounds from reference/spec_bounds' primitives) and the per-engine verdict that
# `compare --tolerance spec` prints. Reads the IR and the interpreter's capture of fragment
# inputs; shares no arithmetic with the evaluators it judges.
file(GLOB FRAGCHECK_SPEC_CHECK_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_spec_check STATIC ${FRAGCHECK_SPEC_CHECK_SOURCES})
fragcheck_expose(fragcheck_spec_check spec_check)
target_link_libraries(fragcheck_spec_check PUBLIC fragcheck_engines fragcheck_scene fragcheck_compare fragcheck_interp
  fragcheck_ir fragcheck_texture fragcheck_reference PRIVATE fragcheck_warnings)
target_compile_options(fragcheck_spec_check PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O2>)
