# Installing fragcheck (`cmake --install`) and packaging it (`cpack`, a Debian package):
#   bin/fragcheck                              the command line
#   libexec/fragcheck/fragcheck-mesa-worker    the Mesa oracle's worker process
#   share/fragcheck/include/...                the headers the cpp engine's kernels include
#   lib/cmake/fragcheck/                       find_package(fragcheck): fragcheck::fragcheck and
#                                              fragcheck_emit_cpp()
#   share/doc/fragcheck/                       README and docs
# An installed fragcheck finds the worker and the headers relative to its own bin/
# (reference/mesa/osmesa_renderer.cpp, codegen/host_compiler.cpp), so the tree can be moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS fragcheck RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fragcheck-mesa-worker RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fragcheck)
# The same list as codegen/host_compiler.h kRuntimeHeaders.
foreach(header codegen/runtime/fragcheck_lanes.h interp/stage_kernel.h ir/ops.def ir/semantics.h)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${CMAKE_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_DATADIR}/fragcheck/include/${dir})
endforeach()

# lib/cmake rather than CMAKE_INSTALL_LIBDIR: the package is architecture-independent in this
# respect, and find_package searches <prefix>/lib/cmake on every platform.
set(FRAGCHECK_CMAKE_DIR lib/cmake/fragcheck)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/fragcheckConfig.cmake.in
  ${CMAKE_BINARY_DIR}/fragcheckConfig.cmake INSTALL_DESTINATION ${FRAGCHECK_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fragcheckConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fragcheckConfig.cmake ${CMAKE_BINARY_DIR}/fragcheckConfigVersion.cmake
  DESTINATION ${FRAGCHECK_CMAKE_DIR})

install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fragcheck)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "GLSL ES reference evaluator and test harness (CPU interpreter, C++ cross-compiler, Mesa and analytic oracles)")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "fragcheck maintainers <fragcheck@invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Depends from the binaries' shared libraries (dpkg-shlibdeps): OpenImageIO, OSMesa, libstdc++...
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# --engine cpp builds kernels with the host compiler; emitted headers (emit-cpp) need GLM.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "g++, libglm-dev")
set(CPACK_STRIP_FILES ON)  # the build keeps its debug information; the package need not
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
