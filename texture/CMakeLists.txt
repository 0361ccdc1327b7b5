# Texture units as every engine of ours samples them: texel formats and their conversion,
# mip-chain generation (glGenerateMipmap's arithmetic), completeness and the ES 2.0 / 3.0
# sampling equations. Knows nothing of shaders; uses ir/semantics.h for the shared rounding rules.
file(GLOB FRAGCHECK_TEXTURE_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(fragcheck_texture STATIC ${FRAGCHECK_TEXTURE_SOURCES})
fragcheck_expose(fragcheck_texture texture)
target_link_libraries(fragcheck_texture PUBLIC fragcheck_base PRIVATE fragcheck_ir fragcheck_warnings)
target_compile_options(fragcheck_texture PRIVATE -fno-strict-aliasing $<$<NOT:$<CONFIG:Debug>>:-O3>)
