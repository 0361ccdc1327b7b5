# What every layer above uses and nothing else: user diagnostics, always-on internal checks,
# the stopwatch. Depends on the standard library only.
file(GLOB FRAGCHECK_BASE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_base STATIC ${FRAGCHECK_BASE_SOURCES})
fragcheck_expose(fragcheck_base base)
target_link_libraries(fragcheck_base PRIVATE fragcheck_warnings)
