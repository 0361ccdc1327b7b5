file(GLOB FRAGCHECK_IR_SOURCES CONFIGURE_DEPENDS *.cpp passes/*.cpp)
add_library(fragcheck_ir STATIC ${FRAGCHECK_IR_SOURCES})
fragcheck_expose(fragcheck_ir ir)
target_link_libraries(fragcheck_ir PUBLIC fragcheck_base PRIVATE fragcheck_warnings)
