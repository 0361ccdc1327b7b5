# Writes runtime/glsl_scalar.h (with ir/semantics.h pasted in) into a C++ source as a raw string literal (header_emitter.h
# runtime_source()). Run by the custom command in CMakeLists.txt.
file(READ ${INPUT} text)
# The runtime's one project include, ir/semantics.h, is pasted in, so that emitted headers
# stay self-contained and carry the very rules the interpreter runs.
file(READ ${SEMANTICS} semantics)
string(REPLACE "#include \"ir/semantics.h\"  // replaced by its text in emitted headers (embed_runtime.cmake)"
       "${semantics}" pasted "${text}")
if(pasted STREQUAL text)
  message(FATAL_ERROR "${INPUT} no longer includes ir/semantics.h the way embed_runtime.cmake expects")
endif()
set(text "${pasted}")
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
