# Scene building blocks that need no shader: generated and loaded geometry, camera maths.
file(GLOB FRAGCHECK_SCENE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_scene STATIC ${FRAGCHECK_SCENE_SOURCES})
target_link_libraries(fragcheck_scene PUBLIC glm::glm PRIVATE fragcheck_warnings)
