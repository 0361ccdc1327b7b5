# A project that uses an installed fragcheck the way its users do: find_package(fragcheck),
# fragcheck_emit_cpp() on a shader, and the header compiled into a program (check_package.sh).
cmake_minimum_required(VERSION 3.25)
project(fragcheck_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fragcheck 0.10 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
fragcheck_emit_cpp(SHADER ${SHADER} OUTPUT generated/lighting.hpp NAMESPACE lighting)
add_executable(consumer main.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/lighting.hpp)
target_include_directories(consumer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(consumer PRIVATE glm::glm)
