// Case expansion for the dEQP shader library, as glsShaderLibraryCase.cpp does it: a `both`
// case becomes a _vertex and a _fragment test with a generated counterpart shader, `${...}`
// macros are specialized, and required extensions are injected. Like the parser it depends
// on nothing outside conformance/, so the generated text can be tested on its own.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "conformance/deqp/parser.h"

namespace fragcheck::conformance::deqp {

/// How a case runs: the two halves of a `both` case, an explicit vertex+fragment program, or
/// separable pipeline programs.
enum class Variant : uint8_t { kVertexOnly, kFragmentOnly, kComplete, kPipeline };

/// One runnable test: a case under its full dotted name.
struct CaseInstance {
  std::string name;  // "group.sub.case_vertex"
  const CaseSpec* spec = nullptr;
  Variant variant = Variant::kComplete;
};

/// Flattens the tree in file order. Names are `prefix.group...case`, with _vertex/_fragment
/// for `both` cases; an empty prefix leaves the leading component out. The instances point
/// into `nodes`, which must outlive them.
std::vector<CaseInstance> list_instances(const std::vector<Node>& nodes, const std::string& prefix);

struct ExpandOptions {
  /// Whether the implementation supports an extension (for `require extension`).
  std::function<bool(const std::string&)> extension_supported;
};

enum class ExpandStatus : uint8_t { kOk, kNotSupported, kError };

/// The specialized sources of one instance, ready to compile.
struct ExpandResult {
  ExpandStatus status = ExpandStatus::kOk;
  std::string reason;  // kNotSupported / kError: why
  std::string vertex, fragment;
  std::vector<std::string> enabled_extensions;  // chosen alternatives, in require order
};

/// Specializes one instance. Never throws: an unknown `${NAME}` is kError, an unsupported
/// extension or stage kNotSupported.
ExpandResult expand_case(const CaseSpec& spec, Variant variant, const ExpandOptions& opts);

// Building blocks, exposed for tests.

/// tcu::StringTemplate::specialize: `${NAME}`, `${NAME:single-line}` (newlines become
/// spaces), `${NAME:opt}` (empty when unknown). On an unknown name or a malformed
/// parameter, returns "" and sets `*error`.
std::string specialize_template(const std::string& tmpl,
                                const std::map<std::string, std::string>& params,
                                std::string* error);

/// injectExtensionRequirements: `#extension E : require` lines inserted before the first line
/// that is not a preprocessor directive. Every line of the result ends in '\n'.
std::string inject_extensions(const std::string& code, const std::vector<std::string>& names);

/// genCompareFunctions: the isOk overloads for the output types present.
std::string gen_compare_functions(const ValueBlock& values, bool use_float_types);

/// genVertexShader: the counterpart VS of a _fragment case.
std::string gen_vertex_shader(const CaseSpec& spec);
/// genFragmentShader: the counterpart FS of a _vertex case.
std::string gen_fragment_shader(const CaseSpec& spec);

}  // namespace fragcheck::conformance::deqp
