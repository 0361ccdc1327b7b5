file(GLOB FRAGCHECK_FRONTEND_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_frontend STATIC ${FRAGCHECK_FRONTEND_SOURCES})
fragcheck_expose(fragcheck_frontend frontend)
target_link_libraries(fragcheck_frontend PUBLIC fragcheck_ir
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits fragcheck_warnings)
