# Scene files (JSON: shaders, geometry, camera, lights, material, uniforms, samplers, tolerances)
# and the prepared scene every engine starts from: shader texts, the program compiled once,
# uniform values flattened, textures loaded (image files through OpenImageIO, or patterns) with
# the mip levels live samplers need.
file(GLOB FRAGCHECK_SCENE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_scene STATIC ${FRAGCHECK_SCENE_SOURCES})
fragcheck_expose(fragcheck_scene scene)
target_link_libraries(fragcheck_scene PUBLIC fragcheck_interp fragcheck_texture fragcheck_ir fragcheck_base
  nlohmann_json::nlohmann_json glm::glm
  PRIVATE fragcheck_frontend fragcheck_mesh PkgConfig::OIIO fragcheck_warnings)
