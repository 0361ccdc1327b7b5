// Tests of the dEQP shader-library parser and case expander on small inline .test texts, and
// (when ../shared/conformance exists) on every real gles2/gles3 file.
#include "conformance/deqp/parser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "conformance/deqp/expand.h"

namespace fragcheck::conformance::deqp {
namespace {

ParseResult parse(const std::string& text, const FileLoader& loader = nullptr) {
  return parse_text(text, "t.test", loader);
}

const CaseSpec& first_case(const ParseResult& r) {
  const Node* n = &r.nodes.at(0);
  while (n->kind == Node::Kind::kGroup) n = &n->children.at(0);
  return n->spec;
}

TEST(DeqpParser, ShaderSourceEscapesAndIndentation) {
  // In the file: \\ is a backslash, \n a newline, \t a tab, \" a quote; the first line break
  // after the opening "" is dropped and the first line's 8 columns come off every line.
  const std::string text =
      "case c\n"
      "    vertex \"\"\n"
      "        line1 \\\\ x\n"
      "            indented\\tTab\n"
      "      short\n"
      "        q\\\"q \\n\\q\n"
      "    \"\"\n"
      "    fragment \"\"   \n"
      "\t\tx\n"
      "\t  y\n"
      "\"\"\n"
      "end\n";
  const ParseResult r = parse(text);
  ASSERT_TRUE(r.ok()) << r.error->str();
  const CaseSpec& c = first_case(r);
  ASSERT_EQ(c.program.sources[0].size(), 1u);
  EXPECT_EQ(c.program.sources[0][0], "line1 \\ x\n    indented\tTab\nshort\nq\"q \nq\n");
  // Tabs count 4: "\t\t" is 8 columns, so "\t  y" loses the tab and both spaces.
  EXPECT_EQ(c.program.sources[1][0], "x\ny\n");
}

TEST(DeqpParser, RemoveExtraIndentationQuirks) {
  // A leading line break counts as one indentation column (upstream uses isWhitespace), so
  // here 5 columns come off: "      b" keeps one space.
  EXPECT_EQ(remove_extra_indentation("\n    a\n      b\n"), "\na\n b\n");
  EXPECT_EQ(remove_extra_indentation("  a\r\n  b"), "a\nb");
  EXPECT_EQ(decode_shader_source("  \r\n\tfoo\n\t\tbar\n"), "foo\n\tbar\n");
  EXPECT_EQ(decode_shader_source(" text on first line"), "text on first line");
}

TEST(DeqpParser, ValueRows) {
  const std::string text = R"(
    # comment
    case v   # trailing comment
        desc "a \"quoted\" desc"
        version 300 es
        expect build_successful
        values
        {
            input float f = [ 1.5 | -2.25 | 1.5e-3 | 2.0E+2 | 0.1 ];
            input ivec2 i = [ ivec2(1, -2) | ivec2(-2147483648, 2147483647) | ivec2(0, 0) | ivec2(3, 4) | ivec2(5, 6) ];
            input uvec2 u = [ uvec2(0, 4294967295) | uvec2(1, 2) | uvec2(1, 2) | uvec2(1, 2) | uvec2(1, 2) ];
            output bvec3 b = [ bvec3(true, false, true) | bvec3(false, false, false) | bvec3(true, true, true) | bvec3(true, true, true) | bvec3(true, true, true) ];
            uniform float s = 3.0;
            uniform mat2x3 m = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
            uniform "str.name" = 1.0;
        }
        both "" x ""
    end
  )";
  // `uniform "str.name"` lacks a type: a parse error on that line.
  ParseResult bad = parse(text);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error->line, 15);
  EXPECT_NE(bad.error->str().find("t.test:15: error:"), std::string::npos) << bad.error->str();

  std::string fixed = text;
  fixed.replace(fixed.find("uniform \"str.name\""), 18, "uniform float \"str.name\"");
  const ParseResult r = parse(fixed);
  ASSERT_TRUE(r.ok()) << r.error->str();
  const CaseSpec& c = first_case(r);
  EXPECT_EQ(c.desc, "a \"quoted\" desc");
  EXPECT_EQ(c.version, (GlslVersion{300, true}));
  EXPECT_EQ(c.expect, Expect::kBuildSuccessful);
  EXPECT_EQ(c.line, 3);
  ASSERT_EQ(c.values.inputs.size(), 3u);
  const Value& f = c.values.inputs[0];
  EXPECT_EQ(f.rows(), 5);
  EXPECT_EQ(f.elements[1], -2.25);
  EXPECT_EQ(f.elements[2], static_cast<double>(1.5e-3f));
  EXPECT_EQ(f.elements[3], 200.0);
  EXPECT_EQ(f.elements[4], static_cast<double>(0.1f));  // rounded to binary32 like dEQP
  const Value& i = c.values.inputs[1];
  EXPECT_EQ(i.row(0), (std::vector<double>{1, -2}));
  EXPECT_EQ(i.row(1), (std::vector<double>{-2147483648.0, 2147483647.0}));
  EXPECT_EQ(c.values.inputs[2].row(0), (std::vector<double>{0, 4294967295.0}));
  EXPECT_EQ(c.values.outputs[0].row(0), (std::vector<double>{1, 0, 1}));
  ASSERT_EQ(c.values.uniforms.size(), 3u);
  EXPECT_EQ(c.values.uniforms[0].rows(), 1);  // single value without brackets
  EXPECT_EQ(c.values.uniforms[2].name, "str.name");
  EXPECT_EQ(c.both_source, "x ");
  // Uniforms' row count is not checked against outputs' (as upstream).
  EXPECT_EQ(validate_case(c), "");
}

TEST(DeqpParser, MatrixValuesStayColumnMajor) {
  const ParseResult r = parse(R"(
    case m
        values { input mat2x3 a = mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
                 output mat3x2 b = [ mat3x2(-1.0, -2.0, -3.0, -4.0, -5.0, -6.0) ]; }
        both ""x""
    end)");
  ASSERT_TRUE(r.ok()) << r.error->str();
  const Value& a = first_case(r).values.inputs[0];
  EXPECT_EQ(a.elements, (std::vector<double>{1, 2, 3, 4, 5, 6}));  // column 0 = (1,2,3)
  EXPECT_EQ(matrix_columns(a.type), 2);
  EXPECT_EQ(matrix_rows(a.type), 3);
  EXPECT_EQ(scalar_count(DataType::kMat3x2), 6);
  EXPECT_EQ(float_type_of(DataType::kIvec3), DataType::kVec3);
  EXPECT_EQ(float_type_of(DataType::kBool), DataType::kFloat);
}

TEST(DeqpParser, Requirements) {
  const ParseResult r = parse(R"(
    case r
        require extension { "GL_A" | "GL_B" } in { vertex, fragment }
        require extension { "GL_C" }
        require limit "GL_MAX_DRAW_BUFFERS" > 1
        require full_glsl_es_100_support
        require only_glsl_es_100_support
        require exactly_one_draw_buffer
        vertex ""v""
        fragment ""f""
    end)");
  ASSERT_TRUE(r.ok()) << r.error->str();
  const CaseSpec& c = first_case(r);
  ASSERT_EQ(c.extensions.size(), 2u);
  EXPECT_EQ(c.extensions[0].alternatives, (std::vector<std::string>{"GL_A", "GL_B"}));
  EXPECT_EQ(c.extensions[0].stages, stage_bit(Stage::kVertex) | stage_bit(Stage::kFragment));
  EXPECT_EQ(c.extensions[1].stages, kAllStages);
  ASSERT_EQ(c.capabilities.size(), 4u);
  EXPECT_EQ(c.capabilities[0].limit_name, "GL_MAX_DRAW_BUFFERS");
  EXPECT_EQ(c.capabilities[0].limit_value, 1);
  EXPECT_TRUE(c.has_capability(CapabilityKind::kFullGlslEs100Support));
  EXPECT_TRUE(c.has_capability(CapabilityKind::kOnlyGlslEs100Support));
  EXPECT_TRUE(c.has_capability(CapabilityKind::kExactlyOneDrawBuffer));
}

TEST(DeqpParser, GroupsImportsAndNames) {
  std::map<std::string, std::string> files = {
      {"dir/sub/inc.test", "case imported\n both \"\"x\"\"\nend\n"},
  };
  FileLoader loader = [&](const std::string& p) -> std::optional<std::string> {
    auto it = files.find(p);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
  const std::string text = R"(
    group outer "Outer"
        group uniform "a keyword as a group name"
            case a
                vertex ""v""
                fragment ""f""
            end
        end
        import "sub/inc.test"
        case b
            both ""x""
        end
    end
    case top
        pipeline_program
            active_stages { vertex, fragment }
            vertex ""v""
            fragment ""f""
        end
    end)";
  const ParseResult r = parse_text(text, "dir/main.test", loader);
  ASSERT_TRUE(r.ok()) << r.error->str();
  const std::vector<CaseInstance> inst = list_instances(r.nodes, "main");
  std::vector<std::string> names;
  for (const auto& i : inst) names.push_back(i.name);
  EXPECT_EQ(names, (std::vector<std::string>{"main.outer.uniform.a", "main.outer.imported_vertex",
                                             "main.outer.imported_fragment", "main.outer.b_vertex",
                                             "main.outer.b_fragment", "main.top"}));
  EXPECT_EQ(inst[0].variant, Variant::kComplete);
  EXPECT_EQ(inst[1].variant, Variant::kVertexOnly);
  EXPECT_EQ(inst[1].spec->file, "dir/sub/inc.test");
  EXPECT_EQ(inst[5].variant, Variant::kPipeline);
  EXPECT_EQ(expand_case(*inst[5].spec, inst[5].variant, {}).status, ExpandStatus::kNotSupported);

  // A missing import is reported at the import line of the importing file.
  const ParseResult missing = parse_text("\n\nimport \"nope.test\"\n", "dir/main.test", loader);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error->str(),
            "dir/main.test:3: error: cannot read imported file 'dir/nope.test'");
  // An error inside the imported file names that file and line.
  files["dir/bad.test"] = "case x\n  bogus\nend\n";
  const ParseResult inner = parse_text("import \"bad.test\"", "dir/main.test", loader);
  ASSERT_FALSE(inner.ok());
  EXPECT_EQ(inner.error->file, "dir/bad.test");
  EXPECT_EQ(inner.error->line, 2);
  // Cycles end in an error, not a stack overflow.
  files["dir/loop.test"] = "import \"loop.test\"";
  const ParseResult loop = parse_text("import \"loop.test\"", "dir/main.test", loader);
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error->message.find("import"), std::string::npos);
}

struct ErrorCase {
  const char* text;
  int line;
  const char* fragment;  // expected in the message
};

TEST(DeqpParser, ErrorsHaveLineNumbers) {
  const ErrorCase cases[] = {
      {"case a\n  both \"\"\n  never closed\n", 2, "unterminated shader source"},
      {"case a\n  desc \"open\n", 2, "unterminated string"},
      {"case a\n  version 100\nend\n", 3, "Unknown GLSL version"},
      {"case a\n  version 300 es\n  values {}\n  values {}\nend\n", 4, "multiple value blocks"},
      {"case a\n  expect maybe\nend\n", 2, "invalid expected result value"},
      {"\n\n  @\n", 3, "invalid character '@'"},
      {"group g \"d\"\n  case a\n    both \"\"x\"\"\n  end\n", 5,
       "unexpected token while parsing shader group: <EOF>"},
      {"case a\n values { input float x = [ 1 ]; }\nend\n", 2, "expecting '<float>'"},
      {"case a\n values { input vec2 x = vec3(1.0, 2.0); }\nend\n", 2, "expecting 'vec2'"},
      {"case a\n values { input float x = 1.0e; }\nend\n", 2, "malformed exponent"},
      {"case a\n both \"\"x\"\"\n vertex \"\"y\"\"\nend\n", 1, "'both' cannot be mixed"},
      {"case a\n require extension { \"A\" } in { vertex, vertex }\nend\n", 2, "stage already set"},
      {"case a\n require magic\nend\n", 2, "invalid requirement value: magic"},
      {"end\n", 1, "invalid token encountered at main level: 'end'"},
      {"case a\n values { input float x = [ 1.0 | ]; }\nend\n", 2, "expecting '<float>'"},
      {"case a\n values { input bool x = 1; }\nend\n", 2, "expecting bool"},
      {"case a\n  both \"\"x\\", 2, "unterminated shader source"},
      {"case a\n", 2, "unexpected token while parsing shader case: <EOF>"},
  };
  for (const ErrorCase& ec : cases) {
    const ParseResult r = parse(ec.text);
    ASSERT_FALSE(r.ok()) << ec.text;
    EXPECT_EQ(r.error->line, ec.line) << ec.text << "\n" << r.error->str();
    EXPECT_NE(r.error->message.find(ec.fragment), std::string::npos) << ec.text << "\n"
                                                                     << r.error->str();
    EXPECT_TRUE(r.nodes.empty());
  }
}

TEST(DeqpParser, GarbageNeverCrashes) {
  // Every prefix of a valid file, and some noise, gives a result or an error.
  const std::string text = R"(group g "d"
    case c
        values { input vec2 in0 = [ vec2(1.0, -2.5e+1) | vec2(0.0, 1.0) ]; output float out0 = [ 1.0 | 2.0 ]; }
        require extension { "GL_OES_standard_derivatives" } in { fragment }
        both ""
            precision mediump float;
            ${DECLARATIONS}
            void main() { out0 = in0.x; ${OUTPUT} }
        ""
    end
end
)";
  for (size_t n = 0; n <= text.size(); ++n) (void)parse(text.substr(0, n));
  std::string noise;
  for (int i = 0; i < 2000; ++i) noise += static_cast<char>((i * 7919) % 256);
  (void)parse(noise);
  (void)parse(std::string("case \0 end", 10));
  SUCCEED();
}

TEST(DeqpParser, ValidateCase) {
  const ParseResult r = parse(R"(
    case a
        values { input float x = [ 1.0 | 2.0 ]; output float y = [ 1.0 ]; }
        both ""x""
    end
    case b
        values { input float x = [ 1.0 | 2.0 ]; input float z = [ 1.0 ]; }
        both ""x""
    end
    case c
        vertex ""v""
    end
    case d
        version 300 es
        require full_glsl_es_100_support
        both ""x""
    end)");
  ASSERT_TRUE(r.ok()) << r.error->str();
  EXPECT_NE(validate_case(r.nodes[0].spec).find("input and output"), std::string::npos);
  EXPECT_NE(validate_case(r.nodes[1].spec).find("invalid number of scalars"), std::string::npos);
  EXPECT_NE(validate_case(r.nodes[2].spec).find("vertex and fragment"), std::string::npos);
  EXPECT_NE(validate_case(r.nodes[3].spec).find("other GLSL version"), std::string::npos);
}

const char* kBothCase = R"(
case add
    values
    {
        input float in0 = [ 1.0 | 2.0 ];
        input int in1 = [ 1 | 2 ];
        output bool out0 = [ true | false ];
    }
    both ""
        precision mediump float;
        ${DECLARATIONS}
        void main()
        {
            ${SETUP}
            out0 = in0 + float(in1) > 2.5;
            ${OUTPUT}
        }
    ""
end
)";

TEST(DeqpExpand, BothFragmentVariantEs100) {
  const ParseResult r = parse(kBothCase);
  ASSERT_TRUE(r.ok()) << r.error->str();
  const ExpandResult e = expand_case(r.nodes[0].spec, Variant::kFragmentOnly, {});
  ASSERT_EQ(e.status, ExpandStatus::kOk) << e.reason;
  EXPECT_EQ(e.vertex,
            "#version 100\n"
            "precision highp float;\n"
            "precision highp int;\n"
            "\n"
            "attribute highp vec4 dEQP_Position;\n"
            "attribute float a_in0;\n"
            "varying float in0;\n"
            "attribute float a_in1;\n"
            "varying float v_in1;\n"
            "\n"
            "void main()\n"
            "{\n"
            "\tgl_Position = dEQP_Position;\n"
            "\tin0 = a_in0;\n"
            "\tv_in1 = a_in1;\n"
            "}\n");
  EXPECT_EQ(e.fragment,
            "precision mediump float;\n"
            "bool isOk (bool a, bool b)   { return (a == b); }\n"
            "varying float in0;\n"
            "varying float v_in1;\n"
            "uniform bool ref_out0;\n"
            "bool out0;\n"
            "\n"
            "void main()\n"
            "{\n"
            "    int in1 = int(v_in1 * 1.0025);\n"
            "\n"
            "    out0 = in0 + float(in1) > 2.5;\n"
            "    bool RES = isOk(out0, ref_out0);\n"
            "gl_FragColor = vec4(RES, RES, RES, 1.0);\n"
            "\n"
            "}\n");
}

TEST(DeqpExpand, BothVertexVariantEs100) {
  const ParseResult r = parse(kBothCase);
  ASSERT_TRUE(r.ok()) << r.error->str();
  const ExpandResult e = expand_case(r.nodes[0].spec, Variant::kVertexOnly, {});
  ASSERT_EQ(e.status, ExpandStatus::kOk) << e.reason;
  EXPECT_EQ(e.vertex,
            "precision mediump float;\n"
            "attribute highp vec4 dEQP_Position;\n"
            "attribute float in0;\n"
            "attribute float a_in1;\n"
            "varying float v_out0;\n"
            "bool out0;\n"
            "\n"
            "void main()\n"
            "{\n"
            "    int in1 = int(a_in1);\n"
            "\n"
            "    out0 = in0 + float(in1) > 2.5;\n"
            "    gl_Position = dEQP_Position;\n"
            "v_out0 = float(out0);\n"
            "\n"
            "}\n");
  EXPECT_EQ(e.fragment,
            "#version 100\n"
            "precision mediump float;\n"
            "precision mediump int;\n"
            "\n"
            "bool isOk (float a, bool b) { return ((a > 0.5) == b); }\n"
            "\n"
            "varying float v_out0;\n"
            "uniform bool ref_out0;\n"
            "\n"
            "void main()\n"
            "{\n"
            "\tbool RES = isOk(v_out0, ref_out0);\n"
            "gl_FragColor = vec4(RES, RES, RES, 1.0);\n"
            "}\n");
}

TEST(DeqpExpand, BothEs300UsesInOutAndFragColor) {
  const ParseResult r = parse(R"(
    case c
        version 300 es
        values { input uint in0 = [ 1 ]; output vec2 out0 = [ vec2(1.0, 2.0) ]; }
        both ""
            #version 300 es
            precision mediump float;
            ${DECLARATIONS}
            void main() { ${SETUP} out0 = vec2(float(in0), 2.0); ${OUTPUT} }
        ""
    end)");
  ASSERT_TRUE(r.ok()) << r.error->str();
  const CaseSpec& c = r.nodes[0].spec;
  const ExpandResult f = expand_case(c, Variant::kFragmentOnly, {});
  ASSERT_EQ(f.status, ExpandStatus::kOk) << f.reason;
  EXPECT_EQ(f.fragment,
            "#version 300 es\n"
            "precision mediump float;\n"
            "bool isOk (vec2 a, vec2 b, float eps) { return all(lessThanEqual(abs(a-b), "
            "(eps*abs(b) + eps))); }\n"
            "layout(location = 0) out mediump vec4 dEQP_FragColor;\n"
            "in float v_in0;\n"
            "uniform vec2 ref_out0;\n"
            "vec2 out0;\n"
            "\n"
            "void main() { uint in0 = uint(v_in0);\n"  // no 1.0025 for uint
            " out0 = vec2(float(in0), 2.0); bool RES = isOk(out0, ref_out0, 0.05);\n"
            "dEQP_FragColor = vec4(RES, RES, RES, 1.0);\n"
            " }\n");
  EXPECT_NE(f.vertex.find("#version 300 es\n"), std::string::npos);
  EXPECT_NE(f.vertex.find("in highp vec4 dEQP_Position;\nin float a_in0;\nout float v_in0;\n"),
            std::string::npos);
  const ExpandResult v = expand_case(c, Variant::kVertexOnly, {});
  ASSERT_EQ(v.status, ExpandStatus::kOk) << v.reason;
  EXPECT_EQ(v.fragment,
            "#version 300 es\n"
            "precision highp float;\n"
            "precision highp int;\n"
            "\n"
            "layout(location = 0) out mediump vec4 dEQP_FragColor;\n"
            "\n"
            "bool isOk (vec2 a, vec2 b, float eps) { return all(lessThanEqual(abs(a-b), "
            "(eps*abs(b) + eps))); }\n"
            "\n"
            "in vec2 out0;\n"
            "uniform vec2 ref_out0;\n"
            "\n"
            "void main()\n"
            "{\n"
            "\tbool RES = isOk(out0, ref_out0, 0.05);\n"
            "dEQP_FragColor = vec4(RES, RES, RES, 1.0);\n"
            "}\n");
}

TEST(DeqpExpand, CompleteCaseMacros) {
  // `s.f` is one identifier token ('.' is a name character); it is a struct-member path, so
  // no declaration is generated for it.
  const ParseResult r2 = parse(R"(
    case c
        values { input int in0 = [ 1 ]; output mat2 out0 = [ mat2(1.0, 0.0, 0.0, 1.0) ];
                 uniform float u = [ 1.0 ]; uniform float s.f = [ 1.0 ]; }
        vertex ""
            ${VERTEX_DECLARATIONS}
            void main() { ${VERTEX_SETUP} ${VERTEX_OUTPUT} }
        ""
        fragment ""
            precision mediump float;
            ${FRAGMENT_DECLARATIONS}
            void main() { ${FRAGMENT_OUTPUT} ${FRAG_COLOR}; }
        ""
    end)");
  ASSERT_TRUE(r2.ok()) << r2.error->str();
  EXPECT_EQ(r2.nodes[0].spec.values.uniforms[1].name, "s.f");
  const ExpandResult e = expand_case(r2.nodes[0].spec, Variant::kComplete, {});
  ASSERT_EQ(e.status, ExpandStatus::kOk) << e.reason;
  EXPECT_EQ(e.vertex,
            "attribute highp vec4 dEQP_Position;\n"
            "attribute float a_in0;\n"
            "uniform float u;\n"
            "\n"
            "void main() { int in0 = int(a_in0);\n"
            " gl_Position = dEQP_Position;\n"
            " }\n");
  EXPECT_EQ(e.fragment,
            "precision mediump float;\n"
            "bool isOk (mat2 a, mat2 b, float eps) { vec2 diff = max(abs(a[0]-b[0]), "
            "abs(a[1]-b[1])); return all(lessThanEqual(diff, vec2(eps))); }\n"
            "uniform mat2 ref_out0;\n"
            "mat2 out0;\n"
            "uniform float u;\n"
            "\n"
            "void main() { bool RES = isOk(out0, ref_out0, 0.05);\n"
            "gl_FragColor = vec4(RES, RES, RES, 1.0);\n"
            " gl_FragColor; }\n");
}

TEST(DeqpExpand, TemplateErrorsAndFlags) {
  std::string err;
  const std::map<std::string, std::string> p = {{"A", "x\ny\n"}};
  EXPECT_EQ(specialize_template("[${A:single-line}]", p, &err), "[x y ]");
  EXPECT_EQ(err, "");
  EXPECT_EQ(specialize_template("[${B:opt}]", p, &err), "[]");
  EXPECT_EQ(specialize_template("${B}", p, &err), "");
  EXPECT_NE(err.find("'B' not found"), std::string::npos);
  err.clear();
  specialize_template("${A:weird}", p, &err);
  EXPECT_NE(err.find("unrecognized flag"), std::string::npos);
  err.clear();
  specialize_template("${A", p, &err);
  EXPECT_NE(err.find("no '}'"), std::string::npos);

  // An unknown macro in a case is an expansion error (dEQP: InternalError -> Fail), and a
  // complete-case macro is unknown in a both case.
  const ParseResult r = parse("case c\n both \"\"${FRAG_COLOR}\"\"\nend\n");
  ASSERT_TRUE(r.ok());
  const ExpandResult e = expand_case(r.nodes[0].spec, Variant::kVertexOnly, {});
  EXPECT_EQ(e.status, ExpandStatus::kError);
  EXPECT_NE(e.reason.find("FRAG_COLOR"), std::string::npos);
}

TEST(DeqpExpand, ExtensionsInjectedAfterDirectives) {
  EXPECT_EQ(
      inject_extensions("#version 300 es\n  #define X\nprecision mediump float;\nx", {"GL_E"}),
      "#version 300 es\n  #define X\n#extension GL_E : require\nprecision mediump float;\nx\n");
  // A blank line is not a directive.
  EXPECT_EQ(inject_extensions("#version 100\n\n#define X\n", {"GL_E"}),
            "#version 100\n#extension GL_E : require\n\n#define X\n");
  // Only directives: nothing is inserted (as upstream).
  EXPECT_EQ(inject_extensions("#version 100\n", {"GL_E"}), "#version 100\n");
  EXPECT_EQ(inject_extensions("abc", {}), "abc");

  const ParseResult r = parse(R"(
    case c
        require extension { "GL_X" | "GL_OES_standard_derivatives" } in { fragment }
        both ""
            precision mediump float;
            ${DECLARATIONS}
            void main() { ${OUTPUT} }
        ""
    end)");
  ASSERT_TRUE(r.ok()) << r.error->str();
  ExpandOptions opts;
  opts.extension_supported = [](const std::string& e) {
    return e == "GL_OES_standard_derivatives";
  };
  const ExpandResult f = expand_case(r.nodes[0].spec, Variant::kFragmentOnly, opts);
  ASSERT_EQ(f.status, ExpandStatus::kOk) << f.reason;
  EXPECT_EQ(f.fragment.rfind("#extension GL_OES_standard_derivatives : require\nprecision", 0), 0u);
  EXPECT_EQ(f.vertex.find("#extension"), std::string::npos);  // generated side: never
  const ExpandResult v = expand_case(r.nodes[0].spec, Variant::kVertexOnly, opts);
  ASSERT_EQ(v.status, ExpandStatus::kOk) << v.reason;
  EXPECT_EQ(v.vertex.find("#extension"), std::string::npos);  // not listed for vertex
  opts.extension_supported = [](const std::string&) { return false; };
  const ExpandResult none = expand_case(r.nodes[0].spec, Variant::kFragmentOnly, opts);
  EXPECT_EQ(none.status, ExpandStatus::kNotSupported);
  EXPECT_NE(none.reason.find("GL_X, GL_OES_standard_derivatives"), std::string::npos);
}

#ifdef FRAGCHECK_SHARED_DIR
TEST(DeqpParser, EverySharedFileParses) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(FRAGCHECK_SHARED_DIR) / "conformance/deqp/data";
  if (!fs::is_directory(root)) GTEST_SKIP() << "no dEQP data at " << root.string();
  // Instance counts of the staged snapshot (RUNNER-NOTES B.10).
  const std::map<std::string, size_t> expected = {{"gles2", 2793}, {"gles3", 5596}};
  ExpandOptions opts;
  opts.extension_supported = [](const std::string&) { return true; };
  for (const auto& [suite, count] : expected) {
    const fs::path dir = root / suite / "shaders";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "missing " << dir.string();
    size_t total = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".test") continue;
      const ParseResult r = parse_file(entry.path().string());
      ASSERT_TRUE(r.ok()) << r.error->str();
      const auto instances = list_instances(r.nodes, entry.path().stem().string());
      EXPECT_FALSE(instances.empty()) << entry.path();
      for (const CaseInstance& inst : instances) {
        EXPECT_EQ(validate_case(*inst.spec), "") << inst.name;
        const ExpandResult e = expand_case(*inst.spec, inst.variant, opts);
        EXPECT_EQ(e.status, ExpandStatus::kOk) << inst.name << ": " << e.reason;
      }
      total += instances.size();
    }
    EXPECT_EQ(total, count) << suite;
  }
}
#endif

}  // namespace
}  // namespace fragcheck::conformance::deqp
