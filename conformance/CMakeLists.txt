file(GLOB FRAGCHECK_CONFORMANCE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_conformance STATIC ${FRAGCHECK_CONFORMANCE_SOURCES})
target_link_libraries(fragcheck_conformance PUBLIC fragcheck_frontend fragcheck_interp
  PRIVATE fragcheck_warnings)
