# Comparing images: metrics against a reference (RGBA8 steps, float errors, ULPs), heat maps and
# side-by-side images, the error-against-time plot. Knows images, not engines or scenes.
file(GLOB FRAGCHECK_COMPARE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_compare STATIC ${FRAGCHECK_COMPARE_SOURCES})
fragcheck_expose(fragcheck_compare compare)
target_link_libraries(fragcheck_compare PUBLIC fragcheck_base nlohmann_json::nlohmann_json
  PRIVATE fragcheck_interp PkgConfig::OIIO fragcheck_warnings)
