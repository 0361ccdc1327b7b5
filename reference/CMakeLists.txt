# Independent oracles. Nothing here links or includes frontend/, ir/ or interp/.
file(GLOB FRAGCHECK_REFERENCE_SOURCES CONFIGURE_DEPENDS phong/*.cpp texture/*.cpp mesa/*.cpp spec_bounds/*.cpp)
add_library(fragcheck_reference STATIC ${FRAGCHECK_REFERENCE_SOURCES})
fragcheck_expose(fragcheck_reference reference)
target_link_libraries(fragcheck_reference PUBLIC glm::glm PRIVATE fragcheck_warnings)

# The Mesa side runs in its own process (one driver per process, crashes contained): the
# library above only spawns it; this executable is the only code that links OSMesa.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB FRAGCHECK_MESA_WORKER_SOURCES CONFIGURE_DEPENDS mesa/worker/*.cpp)
if(FRAGCHECK_MESA_WORKER_SOURCES)
  add_executable(fragcheck-mesa-worker ${FRAGCHECK_MESA_WORKER_SOURCES})
  target_link_libraries(fragcheck-mesa-worker PRIVATE fragcheck_reference PkgConfig::OSMESA fragcheck_warnings)
  set_target_properties(fragcheck-mesa-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
