// Word-level entry points for emitted functions (entry_table.h).
#include "codegen/header/entry_table.h"

#include "codegen/header/cpp_types.h"

namespace fragcheck::codegen::header {

std::vector<const ir::InterfaceVar*> entry_uniforms(const ir::FunctionModule& f) {
  std::vector<const ir::InterfaceVar*> out;
  for (const ir::InterfaceVar& u : f.module.uniforms)
    if (!u.type.is_sampler() && u.name.rfind("gl_", 0) != 0) out.push_back(&u);
  return out;
}

namespace {

std::string read_word(const ir::Type& t, uint32_t k, const std::string& words, uint32_t index) {
  return "fragcheck_glsl::from_bits<" + cpp_scalar(t.slot_scalar(k)) + ">(" + words + "[" + std::to_string(index) + "])";
}

}  // namespace

std::string emit_entry_table(const std::vector<const ir::FunctionModule*>& functions, const EmitContext& ctx) {
  std::string s = "\n/// Word-level entry points (emit-cpp --entry-table): inputs, outputs and uniforms as 32-bit\n"
                  "/// words in the order of the function's IR interface (ir::FunctionModule).\n"
                  "namespace entries {\n"
                  "struct Entry {\n  const char* signature;  // glslang's mangled name\n"
                  "  void (*call)(const uint32_t* in, uint32_t* out, const uint32_t* uniforms);\n};\n";
  std::string table;
  for (size_t n = 0; n < functions.size(); ++n) {
    const ir::FunctionModule& f = *functions[n];
    std::string name = "entry_" + std::to_string(n);
    s += "\n// " + f.name + "\ninline void " + name +
         "([[maybe_unused]] const uint32_t* fc_in, [[maybe_unused]] uint32_t* fc_out, "
         "[[maybe_unused]] const uint32_t* fc_uniforms) {\n";
    uint32_t in_word = 0;
    std::string args;
    for (const ir::FunctionParam& p : f.params) {
      std::string local = "p_" + identifier(p.name);
      s += "  " + cpp_type(p.type) + " " + local + "{};\n";
      if (p.qualifier != ir::FunctionParam::Qualifier::kOut)
        for (uint32_t k = 0; k < p.type.slot_count(); ++k)
          s += "  " + element_path(local, p.type, k) + " = " + read_word(p.type, k, "fc_in", in_word++) + ";\n";
      args += (args.empty() ? "" : ", ") + local;
    }
    if (reads_uniforms(f)) {
      s += "  " + ctx.uniforms_type + " fc_u{};\n";
      uint32_t w = 0;
      for (const ir::InterfaceVar* u : entry_uniforms(f))
        for (uint32_t k = 0; k < u->type.slot_count(); ++k)
          s += "  " + element_path("fc_u." + identifier(u->name), u->type, k) + " = " +
               read_word(u->type, k, "fc_uniforms", w++) + ";\n";
      args += std::string(args.empty() ? "" : ", ") + "fc_u";
    }
    bool returns = f.return_type.slot_count() > 0;
    s += std::string("  ") + (returns ? "const auto fc_result = " : "") + identifier(f.name) + "(" + args + ");\n";
    uint32_t out_word = 0;
    if (returns)
      for (uint32_t k = 0; k < f.return_type.slot_count(); ++k)
        s += "  fc_out[" + std::to_string(out_word++) + "] = fragcheck_glsl::to_bits(" +
             element_path("fc_result", f.return_type, k) + ");\n";
    for (const ir::FunctionParam& p : f.params) {
      if (p.qualifier == ir::FunctionParam::Qualifier::kIn) continue;
      for (uint32_t k = 0; k < p.type.slot_count(); ++k)
        s += "  fc_out[" + std::to_string(out_word++) + "] = fragcheck_glsl::to_bits(" +
             element_path("p_" + identifier(p.name), p.type, k) + ");\n";
    }
    s += "}\n";
    table += "    {\"" + f.mangled + "\", &" + name + "},\n";
  }
  if (functions.empty()) return s + "}  // namespace entries\n";
  s += "\ninline constexpr Entry kAll[] = {\n" + table + "};\n}  // namespace entries\n";
  return s;
}

}  // namespace fragcheck::codegen::header
