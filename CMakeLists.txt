cmake_minimum_required(VERSION 3.25)
project(fragcheck VERSION 0.10.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FRAGCHECK_WERROR "Treat warnings as errors" OFF)
option(FRAGCHECK_SANITIZE "Build with ASan + UBSan" OFF)
option(FRAGCHECK_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)

find_package(Threads REQUIRED)          # must precede glslang (its config lacks find_dependency)
find_package(glslang CONFIG REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config for it names opencv include paths and
# tool binaries that its -dev package does not pull in.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)

add_library(fragcheck_warnings INTERFACE)
target_compile_options(fragcheck_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)
if(FRAGCHECK_WERROR)
  target_compile_options(fragcheck_warnings INTERFACE -Werror)
endif()
if(FRAGCHECK_SANITIZE)
  # glslang is built without RTTI, so UBSan's vptr check (which needs its typeinfo) is off.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(FRAGCHECK_FUZZ)
  # Coverage instrumentation for every library; fuzz/ links libFuzzer's driver into its targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Strict IEEE: results must stay within the spec's precision, so no fast-math anywhere.
add_compile_options(-fno-fast-math -ffp-contract=off)

include(cmake/fragcheck_layers.cmake)

add_subdirectory(base)
add_subdirectory(reference)
add_subdirectory(mesh)
add_subdirectory(ir)
add_subdirectory(texture)
add_subdirectory(frontend)
add_subdirectory(interp)
add_subdirectory(codegen)
add_subdirectory(scene)
add_subdirectory(compare)
add_subdirectory(engines)
add_subdirectory(spec_check)
add_subdirectory(fuzz_diff)
add_subdirectory(conformance)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(bench)

enable_testing()
include(cmake/fragcheck_install.cmake)

add_subdirectory(tests)
add_subdirectory(examples/unit-test)
