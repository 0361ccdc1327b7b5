# Engines: everything that turns a prepared scene into an image fragcheck compares (the
# interpreter and the cpp engine, Mesa through reference/, the analytic and exact oracles),
# behind one interface and one registry.
file(GLOB FRAGCHECK_ENGINES_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_engines STATIC ${FRAGCHECK_ENGINES_SOURCES})
fragcheck_expose(fragcheck_engines engines)
target_link_libraries(fragcheck_engines PUBLIC fragcheck_scene fragcheck_compare fragcheck_interp fragcheck_texture
  fragcheck_reference fragcheck_base PRIVATE fragcheck_codegen fragcheck_warnings)
