# Triangle meshes that need no shader: generated plane / UV sphere / torus, the OBJ loader,
# smooth normals. Depends on GLM only.
file(GLOB FRAGCHECK_MESH_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_mesh STATIC ${FRAGCHECK_MESH_SOURCES})
fragcheck_expose(fragcheck_mesh mesh)
target_link_libraries(fragcheck_mesh PUBLIC glm::glm PRIVATE fragcheck_warnings)
