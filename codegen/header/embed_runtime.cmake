# Writes runtime/glsl_scalar.h into a C++ source as a raw string literal (header_emitter.h
# runtime_source()). Run by the custom command in CMakeLists.txt.
file(READ ${INPUT} text)
string(FIND "${text}" ")glsl_runtime\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw string delimiter")
endif()
file(WRITE ${OUTPUT} "// Generated from codegen/header/runtime/glsl_scalar.h by embed_runtime.cmake.\n"
  "#include \"codegen/header/header_emitter.h\"\n"
  "namespace fragcheck::codegen::header {\n"
  "const std::string& runtime_source() {\n"
  "  static const std::string text = R\"glsl_runtime(${text})glsl_runtime\";\n"
  "  return text;\n}\n}  // namespace fragcheck::codegen::header\n")
