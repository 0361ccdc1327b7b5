// Locating things in shader source text, for diagnostics that glslang leaves without a place:
// glslang 12 reports no columns, puts no location on global declarations (linker objects),
// and reports #version problems and some link errors with no line at all.
#pragma once

#include <string>
#include <vector>

namespace fragcheck::frontend {

struct TextPos {
  int line = 0;    // 1-based; 0 = not found
  int column = 0;  // 1-based
  bool found() const { return line > 0; }
};

/// 0-based column of `token` in `line`: as a whole word when the token is an identifier (so
/// 'x' is not found inside "max"), else as a substring. std::string::npos when absent.
size_t find_token(const std::string& line, const std::string& token);

/// 0-based column of the first plain `=` in `line` (not part of ==, <=, +=, ...): where
/// glslang's 'assign' (its name for `=`) is. std::string::npos when there is none.
size_t find_assignment(const std::string& line);

/// The first whole-word occurrence of identifier `name` outside comments and preprocessor
/// lines. GLSL declares before use, so for a global this is its declaration.
TextPos find_declaration(const std::string& source, const std::string& name);

/// The last whole-word occurrence of `name` at or before (line, column): where a call's name
/// is when glslang places the call at its closing parenthesis, or a local's declaration when
/// given the place of its first use.
TextPos find_name_before(const std::string& source, const std::string& name, int line, int column);

/// Offsets of each line's first character in `source` (line 1 at index 0), for the lookups
/// below, which run once per call and must not rescan the text.
std::vector<size_t> line_starts(const std::string& source);

/// The name of the call whose closing parenthesis is at (line, column), where glslang places
/// a built-in call: the identifier before the matching '(' (on this or an earlier line), and
/// where it starts. False when the text there is not a call.
bool call_name_at(const std::string& source, const std::vector<size_t>& starts, int line, int column,
                  std::string* name, TextPos* at);

/// The operator token at (line, column), where glslang places a binary operator: "/", "%=",
/// "<<", "[" ...; empty when there is none.
std::string operator_at(const std::string& source, const std::vector<size_t>& starts, int line, int column);

/// A call written with numeric literals only, `pow(-0.5, 2.0)`: glslang folds it before the
/// tree exists, so the text is the only place it can be seen.
struct LiteralCall {
  std::string name;
  std::vector<double> args;
  TextPos at;  // the name
};

/// Every call of one of `names` whose arguments are all numeric literals (an optional sign,
/// decimal or float syntax, an optional f suffix), outside comments and preprocessor lines.
std::vector<LiteralCall> find_literal_calls(const std::string& source, const std::vector<std::string>& names);

/// A float literal whose binary32 value is not the double glslang keeps (GLSL ES 3.00 §4.1.4:
/// a float literal is a single-precision value, infinity when too large).
struct Binary32Literal {
  TextPos at;
  std::string text;
  bool rewritten = false;  // false: too short to rewrite in place (see binary32_literals)
};

/// `source` with every float literal that overflows binary32 rewritten, in place and at the
/// same length, to one that overflows double too ("1.0e40" -> "9e9999"), and every one that
/// underflows binary32 to zero rewritten to "0.0...". glslang keeps literals in double and
/// folds constant expressions with them (`isinf(1.0e40)` would fold to false); rewritten,
/// they fold as the binary32 values they are. Lines and columns do not move, so every
/// location glslang reports is still right. Four-character literals that overflow ("1e39")
/// have no same-length double overflow and are reported in `found` without a rewrite.
std::string binary32_literals(const std::string& source, std::vector<Binary32Literal>* found);

/// `E.length()` where E ends in ')': a parenthesized expression, a call or a constructor, whose
/// evaluation may have side effects (`(a = b).length()`, `float[2](f(i++), 1.0).length()`).
/// glslang folds the length of a sized array to a constant and drops E; rewritten as
/// `(E, N)`, E is evaluated and the value is still N.
struct LengthOfExpression {
  size_t receiver_begin = 0;  // E's first character
  size_t receiver_end = 0;    // one past E's closing ')'
  size_t method_end = 0;      // one past the method's ')'
  bool parenthesized = false; // E is `( ... )` itself (not a call)
  TextPos at;                 // where "length" is
  TextPos comma_at;           // where the rewrite's ',' is (glslang places the sequence there)
};
std::vector<LengthOfExpression> find_lengths_of_expressions(const std::string& source);

/// `source` with each occurrence rewritten as `(E, N)` (N = lengths[k]), keeping the length of
/// the text and, for a parenthesized E, every column. False when one does not fit.
bool rewrite_lengths_of_expressions(std::string& source, const std::vector<LengthOfExpression>& found,
                                    const std::vector<int>& lengths);

/// The `#version` directive's position (even after comments, where ES 3.00 forbids it).
TextPos find_version_directive(const std::string& source);

}  // namespace fragcheck::frontend
