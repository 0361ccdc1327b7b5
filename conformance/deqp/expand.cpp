// dEQP case expansion. The generated text copies glsShaderLibraryCase.cpp and
// gluShaderLibrary.cpp (genCompareFunctions, injectExtensionRequirements) character for
// character: whitespace and declaration order matter for __LINE__ and for diagnostics that
// point into generated code, and any drift would make our verdicts incomparable with dEQP's.
#include "conformance/deqp/expand.h"

#include <sstream>

namespace fragcheck::conformance::deqp {

namespace {

bool is_float_based(DataType t) { return scalar_kind(t) == ScalarKind::kFloat; }
const char* float_name(DataType t) { return data_type_name(float_type_of(t)); }

// genCompareOp: the RES accumulation and the colour write.
std::string gen_compare_op(const char* dst_vec4, const ValueBlock& values,
                           const char* non_float_prefix) {
  std::ostringstream o;
  bool first = true;
  for (const Value& v : values.outputs) {
    o << (first ? "bool RES = " : "RES = RES && ");
    first = false;
    if (is_float_based(v.type))
      o << "isOk(" << v.name << ", ref_" << v.name << ", 0.05);\n";
    else
      o << "isOk(" << non_float_prefix << v.name << ", ref_" << v.name << ");\n";
  }
  if (first)
    o << dst_vec4 << " = vec4(1.0);\n";
  else
    o << dst_vec4 << " = vec4(RES, RES, RES, 1.0);\n";
  return o.str();
}

// generateUniformDeclarations: `values` uniforms, except struct-member paths.
std::string gen_uniform_declarations(const ValueBlock& values) {
  std::ostringstream o;
  for (const Value& v : values.uniforms)
    if (v.name.find('.') == std::string::npos)
      o << "uniform " << data_type_name(v.type) << " " << v.name << ";\n";
  return o.str();
}

using Params = std::map<std::string, std::string>;

// specializeVertexShader's parameters (the case text is the VS of a `both` case).
Params vertex_only_params(const CaseSpec& spec) {
  const bool io = uses_in_out(spec.version);
  const char* vtx_in = io ? "in" : "attribute";
  const char* vtx_out = io ? "out" : "varying";
  std::ostringstream decl, setup, output;
  output << "gl_Position = dEQP_Position;\n";
  decl << vtx_in << " highp vec4 dEQP_Position;\n";
  for (const Value& v : spec.values.inputs) {
    const char* ref = data_type_name(v.type);
    if (is_float_based(v.type)) {
      decl << vtx_in << " " << float_name(v.type) << " " << v.name << ";\n";
    } else {
      decl << vtx_in << " " << float_name(v.type) << " a_" << v.name << ";\n";
      setup << ref << " " << v.name << " = " << ref << "(a_" << v.name << ");\n";
    }
  }
  for (const Value& v : spec.values.outputs) {
    const char* ft = float_name(v.type);
    if (is_float_based(v.type)) {
      decl << vtx_out << " " << ft << " " << v.name << ";\n";
    } else {
      decl << vtx_out << " " << ft << " v_" << v.name << ";\n";
      decl << data_type_name(v.type) << " " << v.name << ";\n";
      output << "v_" << v.name << " = " << ft << "(" << v.name << ");\n";
    }
  }
  return {{"DECLARATIONS", decl.str()},
          {"SETUP", setup.str()},
          {"OUTPUT", output.str()},
          {"POSITION_FRAG_COLOR", "gl_Position"}};
}

// specializeFragmentShader's parameters (the case text is the FS of a `both` case).
Params fragment_only_params(const CaseSpec& spec) {
  const bool io = uses_in_out(spec.version);
  const char* frag_in = io ? "in" : "varying";
  const char* frag_color = io ? "dEQP_FragColor" : "gl_FragColor";
  std::ostringstream decl, setup;
  decl << gen_compare_functions(spec.values, false);
  const std::string output = gen_compare_op(frag_color, spec.values, "");
  if (io) decl << "layout(location = 0) out mediump vec4 dEQP_FragColor;\n";
  for (const Value& v : spec.values.inputs) {
    const char* ref = data_type_name(v.type);
    if (is_float_based(v.type)) {
      decl << frag_in << " " << float_name(v.type) << " " << v.name << ";\n";
    } else {
      decl << frag_in << " " << float_name(v.type) << " v_" << v.name << ";\n";
      // Upstream's guard against interpolation error before int truncation: ints only.
      const char* offset = scalar_kind(v.type) == ScalarKind::kInt ? " * 1.0025" : "";
      setup << ref << " " << v.name << " = " << ref << "(v_" << v.name << offset << ");\n";
    }
  }
  // Upstream does not declare `values` uniforms here: the case text does ("why are uniforms
  // missing?" in glsShaderLibraryCase.cpp).
  for (const Value& v : spec.values.outputs) {
    const char* ref = data_type_name(v.type);
    decl << "uniform " << ref << " ref_" << v.name << ";\n";
    decl << ref << " " << v.name << ";\n";
  }
  return {{"DECLARATIONS", decl.str()},
          {"SETUP", setup.str()},
          {"OUTPUT", output},
          {"POSITION_FRAG_COLOR", frag_color}};
}

// generateVertexSpecialization (complete cases).
Params complete_vertex_params(const CaseSpec& spec) {
  const char* vtx_in = uses_in_out(spec.version) ? "in" : "attribute";
  std::ostringstream decl, setup;
  decl << vtx_in << " highp vec4 dEQP_Position;\n";
  for (const Value& v : spec.values.inputs) {
    const char* type = data_type_name(v.type);
    if (is_float_based(v.type)) {
      decl << vtx_in << " " << type << " " << v.name << ";\n";
    } else {
      decl << vtx_in << " " << float_name(v.type) << " a_" << v.name << ";\n";
      setup << type << " " << v.name << " = " << type << "(a_" << v.name << ");\n";
    }
  }
  decl << gen_uniform_declarations(spec.values);
  return {{"VERTEX_DECLARATIONS", decl.str()},
          {"VERTEX_SETUP", setup.str()},
          {"VERTEX_OUTPUT", "gl_Position = dEQP_Position;\n"}};
}

// generateFragmentSpecialization (complete cases).
Params complete_fragment_params(const CaseSpec& spec) {
  const bool io = uses_in_out(spec.version);
  const char* frag_color = io ? "dEQP_FragColor" : "gl_FragColor";
  std::ostringstream decl;
  decl << gen_compare_functions(spec.values, false);
  const std::string output = gen_compare_op(frag_color, spec.values, "");
  if (io) decl << "layout(location = 0) out mediump vec4 dEQP_FragColor;\n";
  for (const Value& v : spec.values.outputs) {
    const char* ref = data_type_name(v.type);
    decl << "uniform " << ref << " ref_" << v.name << ";\n";
    decl << ref << " " << v.name << ";\n";
  }
  decl << gen_uniform_declarations(spec.values);
  return {{"FRAGMENT_DECLARATIONS", decl.str()},
          {"FRAGMENT_OUTPUT", output},
          {"FRAG_COLOR", frag_color}};
}

// checkAndSpecializeExtensions: the first supported alternative of each requirement.
struct ChosenExtension {
  std::string name;
  uint32_t stages;
};

bool choose_extensions(const std::vector<RequiredExtension>& required, const ExpandOptions& opts,
                       std::vector<ChosenExtension>* chosen, std::string* reason) {
  for (const RequiredExtension& ext : required) {
    bool found = false;
    for (const std::string& alt : ext.alternatives) {
      if (opts.extension_supported && opts.extension_supported(alt)) {
        chosen->push_back({alt, ext.stages});
        found = true;
        break;
      }
    }
    if (!found) {
      std::string list;
      for (const std::string& alt : ext.alternatives) list += (list.empty() ? "" : ", ") + alt;
      *reason = (ext.alternatives.size() == 1 ? "extension not supported: test requires "
                                              : "extension not supported: test requires any of ") +
                list;
      return false;
    }
  }
  return true;
}

std::vector<std::string> extensions_for(const std::vector<ChosenExtension>& chosen, Stage stage) {
  std::vector<std::string> names;
  for (const auto& c : chosen)
    if (c.stages & stage_bit(stage)) names.push_back(c.name);
  return names;
}

// Specializes one case text; false (with *reason) on a template error.
bool specialize_stage(const std::string& src, const Params& params,
                      const std::vector<std::string>& extensions, Stage stage, std::string* out,
                      std::string* reason) {
  std::string error;
  const std::string base = specialize_template(src, params, &error);
  if (!error.empty()) {
    *reason = std::string("template error in ") + stage_name(stage) + " shader: " + error;
    return false;
  }
  *out = inject_extensions(base, extensions);
  return true;
}

void list_into(const std::vector<Node>& nodes, const std::string& prefix,
               std::vector<CaseInstance>* out) {
  const std::string dot = prefix.empty() ? "" : prefix + ".";
  for (const Node& n : nodes) {
    if (n.kind == Node::Kind::kGroup) {
      list_into(n.children, dot + n.name, out);
      continue;
    }
    const CaseSpec& spec = n.spec;
    if (!spec.both_source.empty()) {
      out->push_back({dot + spec.name + "_vertex", &spec, Variant::kVertexOnly});
      out->push_back({dot + spec.name + "_fragment", &spec, Variant::kFragmentOnly});
    } else if (!spec.pipeline.empty()) {
      out->push_back({dot + spec.name, &spec, Variant::kPipeline});
    } else {
      out->push_back({dot + spec.name, &spec, Variant::kComplete});
    }
  }
}

}  // namespace

std::vector<CaseInstance> list_instances(const std::vector<Node>& nodes,
                                         const std::string& prefix) {
  std::vector<CaseInstance> out;
  list_into(nodes, prefix, &out);
  return out;
}

std::string specialize_template(const std::string& tmpl,
                                const std::map<std::string, std::string>& params,
                                std::string* error) {
  std::string res;
  size_t cur = 0;
  for (;;) {
    const size_t start = tmpl.find("${", cur);
    if (start == std::string::npos) {
      res.append(tmpl, cur, std::string::npos);
      return res;
    }
    res.append(tmpl, cur, start - cur);
    const size_t end = tmpl.find('}', start);
    if (end == std::string::npos) {
      *error = "no '}' found in template parameter";
      return "";
    }
    const std::string param = tmpl.substr(start + 2, end - start - 2);
    std::string name = param;
    bool single_line = false, optional = false;
    const size_t colon = param.find(':');
    if (colon != std::string::npos) {
      name = param.substr(0, colon);
      const std::string flags = param.substr(colon + 1);
      if (flags == "single-line") {
        single_line = true;
      } else if (flags == "opt") {
        optional = true;
      } else {
        *error = "unrecognized flag in ${" + param + "}";
        return "";
      }
    }
    const auto it = params.find(name);
    if (it != params.end()) {
      std::string value = it->second;
      if (single_line)
        for (char& c : value)
          if (c == '\n') c = ' ';
      res += value;
    } else if (!optional) {
      *error = "value for parameter '" + name + "' not found in map";
      return "";
    }
    cur = end + 1;
  }
}

std::string inject_extensions(const std::string& code, const std::vector<std::string>& names) {
  if (names.empty()) return code;
  std::string ext;
  for (const std::string& n : names) ext += "#extension " + n + " : require\n";
  // std::getline semantics: a final line without '\n' is still a line; a trailing '\n' does
  // not start another one.
  std::string out;
  bool injected = false;
  size_t pos = 0;
  while (pos < code.size()) {
    size_t nl = code.find('\n', pos);
    if (nl == std::string::npos) nl = code.size();
    const std::string line = code.substr(pos, nl - pos);
    const size_t first = line.find_first_not_of("\t ");
    const bool directive = first != std::string::npos && line[first] == '#';
    if (!directive && !injected) {
      injected = true;
      out += ext;
    }
    out += line + "\n";
    pos = nl + 1;
  }
  return out;
}

std::string gen_compare_functions(const ValueBlock& values, bool use_float_types) {
  bool found[32] = {};
  for (const Value& v : values.outputs) found[static_cast<int>(v.type)] = true;
  auto has = [&](DataType t) { return found[static_cast<int>(t)]; };
  std::ostringstream s;
  if (use_float_types) {
    if (has(DataType::kBool)) s << "bool isOk (float a, bool b) { return ((a > 0.5) == b); }\n";
    if (has(DataType::kBvec2))
      s << "bool isOk (vec2 a, bvec2 b) { return (greaterThan(a, vec2(0.5)) == b); }\n";
    if (has(DataType::kBvec3))
      s << "bool isOk (vec3 a, bvec3 b) { return (greaterThan(a, vec3(0.5)) == b); }\n";
    if (has(DataType::kBvec4))
      s << "bool isOk (vec4 a, bvec4 b) { return (greaterThan(a, vec4(0.5)) == b); }\n";
    if (has(DataType::kInt))
      s << "bool isOk (float a, int b)  { float atemp = a+0.5; return (float(b) <= atemp && "
           "atemp <= float(b+1)); }\n";
    if (has(DataType::kIvec2))
      s << "bool isOk (vec2 a, ivec2 b) { return (ivec2(floor(a + 0.5)) == b); }\n";
    if (has(DataType::kIvec3))
      s << "bool isOk (vec3 a, ivec3 b) { return (ivec3(floor(a + 0.5)) == b); }\n";
    if (has(DataType::kIvec4))
      s << "bool isOk (vec4 a, ivec4 b) { return (ivec4(floor(a + 0.5)) == b); }\n";
    if (has(DataType::kUint))
      s << "bool isOk (float a, uint b) { float atemp = a+0.5; return (float(b) <= atemp && "
           "atemp <= float(b+1u)); }\n";
    if (has(DataType::kUvec2))
      s << "bool isOk (vec2 a, uvec2 b) { return (uvec2(floor(a + 0.5)) == b); }\n";
    if (has(DataType::kUvec3))
      s << "bool isOk (vec3 a, uvec3 b) { return (uvec3(floor(a + 0.5)) == b); }\n";
    if (has(DataType::kUvec4))
      s << "bool isOk (vec4 a, uvec4 b) { return (uvec4(floor(a + 0.5)) == b); }\n";
  } else {
    if (has(DataType::kBool)) s << "bool isOk (bool a, bool b)   { return (a == b); }\n";
    if (has(DataType::kBvec2)) s << "bool isOk (bvec2 a, bvec2 b) { return (a == b); }\n";
    if (has(DataType::kBvec3)) s << "bool isOk (bvec3 a, bvec3 b) { return (a == b); }\n";
    if (has(DataType::kBvec4)) s << "bool isOk (bvec4 a, bvec4 b) { return (a == b); }\n";
    if (has(DataType::kInt)) s << "bool isOk (int a, int b)     { return (a == b); }\n";
    if (has(DataType::kIvec2)) s << "bool isOk (ivec2 a, ivec2 b) { return (a == b); }\n";
    if (has(DataType::kIvec3)) s << "bool isOk (ivec3 a, ivec3 b) { return (a == b); }\n";
    if (has(DataType::kIvec4)) s << "bool isOk (ivec4 a, ivec4 b) { return (a == b); }\n";
    if (has(DataType::kUint)) s << "bool isOk (uint a, uint b)   { return (a == b); }\n";
    if (has(DataType::kUvec2)) s << "bool isOk (uvec2 a, uvec2 b) { return (a == b); }\n";
    if (has(DataType::kUvec3)) s << "bool isOk (uvec3 a, uvec3 b) { return (a == b); }\n";
    if (has(DataType::kUvec4)) s << "bool isOk (uvec4 a, uvec4 b) { return (a == b); }\n";
  }
  if (has(DataType::kFloat))
    s << "bool isOk (float a, float b, float eps) { return (abs(a-b) <= (eps*abs(b) + eps)); }\n";
  for (DataType t : {DataType::kVec2, DataType::kVec3, DataType::kVec4}) {
    if (!has(t)) continue;
    const char* n = data_type_name(t);
    s << "bool isOk (" << n << " a, " << n << " b, float eps) { return all(lessThanEqual(abs(a-b), "
      << "(eps*abs(b) + eps))); }\n";
  }
  // Matrices: the component-wise max of |a[i]-b[i]| over columns against an absolute eps.
  for (DataType t :
       {DataType::kMat2, DataType::kMat2x3, DataType::kMat2x4, DataType::kMat3x2, DataType::kMat3,
        DataType::kMat3x4, DataType::kMat4x2, DataType::kMat4x3, DataType::kMat4}) {
    if (!has(t)) continue;
    const char* n = data_type_name(t);
    const std::string col = "vec" + std::to_string(matrix_rows(t));
    std::string diff;
    switch (matrix_columns(t)) {
      case 2:
        diff = "max(abs(a[0]-b[0]), abs(a[1]-b[1]))";
        break;
      case 3:
        diff = "max(max(abs(a[0]-b[0]), abs(a[1]-b[1])), abs(a[2]-b[2]))";
        break;
      default:
        diff = "max(max(abs(a[0]-b[0]), abs(a[1]-b[1])), max(abs(a[2]-b[2]), abs(a[3]-b[3])))";
    }
    s << "bool isOk (" << n << " a, " << n << " b, float eps) { " << col << " diff = " << diff
      << "; return all(lessThanEqual(diff, " << col << "(eps))); }\n";
  }
  return s.str();
}

std::string gen_vertex_shader(const CaseSpec& spec) {
  const bool io = uses_in_out(spec.version);
  const char* vtx_in = io ? "in" : "attribute";
  const char* vtx_out = io ? "out" : "varying";
  std::ostringstream r;
  r << version_declaration(spec.version) << "\n";
  r << "precision highp float;\n";
  r << "precision highp int;\n";
  r << "\n";
  r << vtx_in << " highp vec4 dEQP_Position;\n";
  for (const Value& v : spec.values.inputs) {
    const char* ft = float_name(v.type);
    r << vtx_in << " " << ft << " a_" << v.name << ";\n";
    if (is_float_based(v.type))
      r << vtx_out << " " << ft << " " << v.name << ";\n";
    else
      r << vtx_out << " " << ft << " v_" << v.name << ";\n";
  }
  r << "\n";
  r << "void main()\n";
  r << "{\n";
  r << "\tgl_Position = dEQP_Position;\n";
  for (const Value& v : spec.values.inputs) {
    if (is_float_based(v.type))
      r << "\t" << v.name << " = a_" << v.name << ";\n";
    else
      r << "\tv_" << v.name << " = a_" << v.name << ";\n";
  }
  r << "}\n";
  return r.str();
}

std::string gen_fragment_shader(const CaseSpec& spec) {
  const bool io = uses_in_out(spec.version);
  const char* frag_in = io ? "in" : "varying";
  // Fragment highp is optional in ES 1.00 only (supportsFragmentHighp).
  const char* prec = (spec.version == GlslVersion{100, true}) ? "mediump" : "highp";
  std::ostringstream s;
  s << version_declaration(spec.version) << "\n";
  s << "precision " << prec << " float;\n";
  s << "precision " << prec << " int;\n";
  s << "\n";
  if (io) {
    s << "layout(location = 0) out mediump vec4 dEQP_FragColor;\n";
    s << "\n";
  }
  s << gen_compare_functions(spec.values, true);
  s << "\n";
  for (const Value& v : spec.values.outputs) {
    const char* ft = float_name(v.type);
    if (is_float_based(v.type))
      s << frag_in << " " << ft << " " << v.name << ";\n";
    else
      s << frag_in << " " << ft << " v_" << v.name << ";\n";
    s << "uniform " << data_type_name(v.type) << " ref_" << v.name << ";\n";
  }
  s << "\n";
  s << "void main()\n";
  s << "{\n";
  s << "\t";
  s << gen_compare_op(io ? "dEQP_FragColor" : "gl_FragColor", spec.values, "v_");
  s << "}\n";
  return s.str();
}

ExpandResult expand_case(const CaseSpec& spec, Variant variant, const ExpandOptions& opts) {
  ExpandResult r;
  auto fail = [&r](ExpandStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    r.vertex.clear();
    r.fragment.clear();
    return r;
  };
  if (variant == Variant::kPipeline)
    return fail(ExpandStatus::kNotSupported, "separable pipeline programs are not supported");

  std::vector<ChosenExtension> chosen;
  std::string reason;
  if (variant == Variant::kVertexOnly || variant == Variant::kFragmentOnly) {
    if (spec.both_source.empty()) return fail(ExpandStatus::kError, "not a 'both' case");
    if (!choose_extensions(spec.extensions, opts, &chosen, &reason))
      return fail(ExpandStatus::kNotSupported, reason);
    for (const auto& c : chosen) r.enabled_extensions.push_back(c.name);
    // The generated counterpart never gets #extension lines.
    if (variant == Variant::kVertexOnly) {
      if (!specialize_stage(spec.both_source, vertex_only_params(spec),
                            extensions_for(chosen, Stage::kVertex), Stage::kVertex, &r.vertex,
                            &reason))
        return fail(ExpandStatus::kError, reason);
      r.fragment = gen_fragment_shader(spec);
    } else {
      r.vertex = gen_vertex_shader(spec);
      if (!specialize_stage(spec.both_source, fragment_only_params(spec),
                            extensions_for(chosen, Stage::kFragment), Stage::kFragment, &r.fragment,
                            &reason))
        return fail(ExpandStatus::kError, reason);
    }
    return r;
  }

  // Complete case: explicit vertex + fragment sources.
  for (Stage s : {Stage::kGeometry, Stage::kTessControl, Stage::kTessEval})
    if (!spec.program.sources[static_cast<int>(s)].empty())
      return fail(ExpandStatus::kNotSupported,
                  std::string(stage_name(s)) + " shaders are not supported");
  const auto& vs = spec.program.sources[static_cast<int>(Stage::kVertex)];
  const auto& fs = spec.program.sources[static_cast<int>(Stage::kFragment)];
  if (vs.empty() || fs.empty())
    return fail(ExpandStatus::kError, "complete case must have vertex and fragment shaders");
  if (vs.size() > 1 || fs.size() > 1)
    return fail(ExpandStatus::kNotSupported, "several shaders for one stage are not supported");
  if (!choose_extensions(spec.extensions, opts, &chosen, &reason))
    return fail(ExpandStatus::kNotSupported, reason);
  for (const auto& c : chosen) r.enabled_extensions.push_back(c.name);
  if (!specialize_stage(vs[0], complete_vertex_params(spec), extensions_for(chosen, Stage::kVertex),
                        Stage::kVertex, &r.vertex, &reason) ||
      !specialize_stage(fs[0], complete_fragment_params(spec),
                        extensions_for(chosen, Stage::kFragment), Stage::kFragment, &r.fragment,
                        &reason))
    return fail(ExpandStatus::kError, reason);
  return r;
}

}  // namespace fragcheck::conformance::deqp
