file(GLOB FRAGCHECK_INTERP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_interp STATIC ${FRAGCHECK_INTERP_SOURCES})
target_link_libraries(fragcheck_interp PUBLIC fragcheck_ir Threads::Threads PRIVATE fragcheck_warnings)
target_compile_options(fragcheck_interp PRIVATE -fno-strict-aliasing)
