#include "frontend/source_locate.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace fragcheck::frontend {

namespace {

bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!is_ident_char(c)) return false;
  return true;
}

/// Walks the source outside comments, calling f(pos, line, column, line_start) for each
/// character of code; f returns false to stop. Preprocessor lines are skipped when asked.
template <class F>
void walk_code(const std::string& t, bool skip_directives, F f) {
  int line = 1;
  size_t bol = 0;
  bool line_start = true;  // only whitespace (and comments) so far on this line
  for (size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == '\n') {
      ++line;
      bol = i + 1;
      line_start = true;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i + 1 < t.size() && t[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      size_t end = t.find("*/", i + 2);
      size_t stop = end == std::string::npos ? t.size() : end + 2;
      for (size_t k = i; k < stop; ++k)
        if (t[k] == '\n') {
          ++line;
          bol = k + 1;
        }
      i = stop - 1;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '#' && line_start && skip_directives) {
      // to the end of the line, following backslash continuations
      while (i + 1 < t.size() && !(t[i + 1] == '\n' && t[i] != '\\')) {
        if (t[i + 1] == '\n') {
          ++line;
          bol = i + 2;
        }
        ++i;
      }
      continue;
    }
    bool at_start = line_start;
    line_start = false;
    if (!f(i, line, int(i - bol) + 1, at_start)) return;
  }
}

}  // namespace

size_t find_token(const std::string& line, const std::string& token) {
  if (token.empty()) return std::string::npos;
  if (!is_identifier(token)) return line.find(token);
  for (size_t pos = line.find(token); pos != std::string::npos; pos = line.find(token, pos + 1)) {
    bool left = pos == 0 || !is_ident_char(line[pos - 1]);
    bool right = pos + token.size() >= line.size() || !is_ident_char(line[pos + token.size()]);
    if (left && right) return pos;
  }
  return std::string::npos;
}

size_t find_assignment(const std::string& line) {
  static const std::string kBefore = "=<>!+-*/%&|^";
  for (size_t pos = line.find('='); pos != std::string::npos; pos = line.find('=', pos + 1)) {
    bool before = pos > 0 && kBefore.find(line[pos - 1]) != std::string::npos;
    bool after = pos + 1 < line.size() && line[pos + 1] == '=';
    if (!before && !after) return pos;
    if (after) ++pos;  // skip the second '=' of ==
  }
  return std::string::npos;
}

TextPos find_declaration(const std::string& source, const std::string& name) {
  TextPos out;
  if (!is_identifier(name)) return out;
  walk_code(source, true, [&](size_t i, int line, int col, bool) {
    if (source.compare(i, name.size(), name) != 0) return true;
    bool left = i == 0 || !is_ident_char(source[i - 1]);
    bool right = i + name.size() >= source.size() || !is_ident_char(source[i + name.size()]);
    if (!left || !right) return true;
    out.line = line;
    out.column = col;
    return false;
  });
  return out;
}

TextPos find_name_before(const std::string& source, const std::string& name, int line, int column) {
  TextPos out;
  if (!is_identifier(name) || line <= 0) return out;
  walk_code(source, true, [&](size_t i, int l, int col, bool) {
    if (l > line || (l == line && column > 0 && col > column)) return false;
    if (source.compare(i, name.size(), name) != 0) return true;
    bool left = i == 0 || !is_ident_char(source[i - 1]);
    bool right = i + name.size() >= source.size() || !is_ident_char(source[i + name.size()]);
    if (left && right) {
      out.line = l;
      out.column = col;
    }
    return true;
  });
  return out;
}

std::vector<size_t> line_starts(const std::string& source) {
  std::vector<size_t> s{0};
  for (size_t i = 0; i < source.size(); ++i)
    if (source[i] == '\n') s.push_back(i + 1);
  return s;
}

namespace {

/// The offset of 1-based (line, column), or npos when it is not in the text.
size_t offset_of(const std::string& source, const std::vector<size_t>& starts, int line, int column) {
  if (line <= 0 || column <= 0 || size_t(line) > starts.size()) return std::string::npos;
  size_t o = starts[size_t(line) - 1] + size_t(column) - 1;
  size_t end = size_t(line) < starts.size() ? starts[size_t(line)] : source.size();
  return o < end ? o : std::string::npos;
}

TextPos position_of(const std::vector<size_t>& starts, size_t offset) {
  size_t l = 0;
  size_t lo = 0, hi = starts.size();
  while (lo < hi) {  // the last line starting at or before offset
    size_t mid = (lo + hi) / 2;
    if (starts[mid] <= offset) {
      l = mid;
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return TextPos{int(l + 1), int(offset - starts[l] + 1)};
}

}  // namespace

bool call_name_at(const std::string& source, const std::vector<size_t>& starts, int line, int column,
                  std::string* name, TextPos* at) {
  size_t o = offset_of(source, starts, line, column);
  if (o == std::string::npos || source[o] != ')') return false;
  // Back to the matching '(' (a call spans at most a few thousand characters of text).
  int depth = 0;
  size_t i = o + 1, budget = 1u << 16;
  while (i-- > 0 && budget-- > 0) {
    if (source[i] == ')') ++depth;
    else if (source[i] == '(' && --depth == 0) break;
  }
  if (depth != 0 || i == std::string::npos || budget == 0) return false;
  size_t end = i;
  while (end > 0 && std::isspace(static_cast<unsigned char>(source[end - 1]))) --end;
  size_t begin = end;
  while (begin > 0 && is_ident_char(source[begin - 1])) --begin;
  if (begin == end || !is_identifier(source.substr(begin, end - begin))) return false;
  *name = source.substr(begin, end - begin);
  *at = position_of(starts, begin);
  return true;
}

std::string operator_at(const std::string& source, const std::vector<size_t>& starts, int line, int column) {
  size_t o = offset_of(source, starts, line, column);
  if (o == std::string::npos) return "";
  // GLSL's operators, longest first, so "<<=" is not read as "<".
  static const char* const kOperators[] = {"<<=", ">>=", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
                                           "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "++", "--",
                                           "+",   "-",   "*",  "/",  "%",  "<",  ">",  "=",  "!",  "&",
                                           "|",   "^",   "~",  "["};
  for (const char* op : kOperators)
    if (source.compare(o, std::char_traits<char>::length(op), op) == 0) return op;
  return "";
}

std::vector<LiteralCall> find_literal_calls(const std::string& source, const std::vector<std::string>& names) {
  // The code characters with their places, comments and directives left out, so a call can be
  // read as a sequence of tokens.
  std::string code;
  std::vector<TextPos> where;
  walk_code(source, true, [&](size_t i, int line, int col, bool) {
    if (!code.empty() && where.back().line != line) {  // keep tokens on different lines apart
      code.push_back(' ');
      where.push_back(where.back());
    }
    if (i > 0 && std::isspace(static_cast<unsigned char>(source[i - 1])) && !code.empty() && code.back() != ' ') {
      code.push_back(' ');
      where.push_back(where.back());
    }
    code.push_back(source[i]);
    where.push_back(TextPos{line, col});
    return true;
  });
  std::vector<LiteralCall> out;
  auto skip_space = [&](size_t k) {
    while (k < code.size() && code[k] == ' ') ++k;
    return k;
  };
  for (size_t k = 0; k < code.size(); ++k) {
    if (!is_ident_char(code[k]) || (k > 0 && (is_ident_char(code[k - 1]) || code[k - 1] == '.'))) continue;
    size_t e = k;
    while (e < code.size() && is_ident_char(code[e])) ++e;
    std::string word = code.substr(k, e - k);
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      k = e - 1;
      continue;
    }
    size_t p = skip_space(e);
    if (p >= code.size() || code[p] != '(') continue;
    LiteralCall call{word, {}, where[k]};
    bool literal = true;
    for (size_t q = skip_space(p + 1); literal;) {
      // [+-]? digits [. digits] [e[+-]digits] [f|F]
      size_t s = q;
      if (q < code.size() && (code[q] == '-' || code[q] == '+')) q = skip_space(q + 1);
      size_t num = q;
      while (q < code.size() && (std::isdigit(static_cast<unsigned char>(code[q])) || code[q] == '.')) ++q;
      if (q == num) {
        literal = false;
        break;
      }
      if (q < code.size() && (code[q] == 'e' || code[q] == 'E')) {
        ++q;
        if (q < code.size() && (code[q] == '-' || code[q] == '+')) ++q;
        while (q < code.size() && std::isdigit(static_cast<unsigned char>(code[q]))) ++q;
      }
      std::string text = code.substr(num, q - num);
      if (q < code.size() && (code[q] == 'f' || code[q] == 'F')) ++q;
      if (q < code.size() && is_ident_char(code[q])) {  // 0x10, 1u, an identifier: not this form
        literal = false;
        break;
      }
      char* end = nullptr;
      double v = std::strtod(text.c_str(), &end);
      if (end != text.c_str() + text.size()) {
        literal = false;
        break;
      }
      call.args.push_back(code[s] == '-' ? -v : v);
      q = skip_space(q);
      if (q < code.size() && code[q] == ',') {
        q = skip_space(q + 1);
        continue;
      }
      if (q < code.size() && code[q] == ')') break;
      literal = false;
    }
    if (literal && !call.args.empty()) out.push_back(std::move(call));
  }
  return out;
}

TextPos find_version_directive(const std::string& source) {
  TextPos out;
  walk_code(source, false, [&](size_t i, int line, int col, bool line_start) {
    if (source[i] != '#' || !line_start) return true;
    size_t k = i + 1;
    while (k < source.size() && (source[k] == ' ' || source[k] == '\t')) ++k;
    if (source.compare(k, 7, "version") != 0) return true;
    out.line = line;
    out.column = col;
    return false;
  });
  return out;
}

}  // namespace fragcheck::frontend

namespace fragcheck::frontend {

std::string binary32_literals(const std::string& source, std::vector<Binary32Literal>* found) {
  // Which characters are code (comments are not; preprocessor lines are, since a #define's
  // body is code once expanded), with their lines and columns.
  std::vector<TextPos> pos(source.size());
  std::vector<bool> code(source.size(), false);
  walk_code(source, false, [&](size_t i, int line, int col, bool) {
    code[i] = true;
    pos[i] = TextPos{line, col};
    return true;
  });
  std::string out = source;
  auto digit = [&](size_t k) { return k < source.size() && code[k] && std::isdigit(static_cast<unsigned char>(source[k])); };
  for (size_t i = 0; i < source.size(); ++i) {
    if (!code[i] || !(digit(i) || (source[i] == '.' && digit(i + 1)))) continue;
    if (i > 0 && code[i - 1] && (is_ident_char(source[i - 1]) || source[i - 1] == '.')) continue;
    // [digits] [. digits] [e [+-] digits] [f|F], and nothing identifier-like after it.
    size_t q = i;
    bool is_float = false;
    while (digit(q)) ++q;
    if (q < source.size() && source[q] == '.') {
      is_float = true;
      ++q;
      while (digit(q)) ++q;
    }
    if (q < source.size() && (source[q] == 'e' || source[q] == 'E')) {
      size_t e = q + 1;
      if (e < source.size() && (source[e] == '+' || source[e] == '-')) ++e;
      if (digit(e)) {
        is_float = true;
        q = e;
        while (digit(q)) ++q;
      }
    }
    const size_t number_end = q;
    if (q < source.size() && (source[q] == 'f' || source[q] == 'F')) ++q;
    const bool clean = q >= source.size() || !(is_ident_char(source[q]) || source[q] == '.');
    if (!is_float || !clean) {  // an int, hex, a swizzle after a literal ...: skip the token
      while (q < source.size() && (is_ident_char(source[q]) || source[q] == '.')) ++q;
      i = q - 1;
      continue;
    }
    const std::string number = source.substr(i, number_end - i);
    const double v = std::strtod(number.c_str(), nullptr);
    // Rounded to nearest binary32: infinity from FLT_MAX's half step up (its significand is
    // odd, so the tie rounds up), zero at 2^-150 and below (the tie rounds to even).
    const bool overflows = std::fabs(v) >= 0x1.ffffffp+127;
    const bool underflows = v != 0.0 && std::fabs(v) <= 0x1p-150;
    const size_t len = number_end - i;
    std::string replacement;
    if (overflows && len >= 5) {
      replacement = "9e" + std::string(len - 2, '9');  // at least 9e999, past double's range
    } else if (underflows) {
      replacement = len >= 2 ? "0." + std::string(len - 2, '0') : "0";
    }
    const bool wrong = overflows || underflows;
    if (wrong && found) found->push_back(Binary32Literal{pos[i], number, !replacement.empty()});
    if (!replacement.empty()) out.replace(i, len, replacement);
    i = q - 1;
  }
  return out;
}

}  // namespace fragcheck::frontend

namespace fragcheck::frontend {

std::vector<LengthOfExpression> find_lengths_of_expressions(const std::string& source) {
  std::vector<bool> code(source.size(), false);
  std::vector<TextPos> pos(source.size());
  walk_code(source, true, [&](size_t i, int line, int col, bool) {
    code[i] = true;
    pos[i] = TextPos{line, col};
    return true;
  });
  auto skip_space_back = [&](size_t k) {  // the last code character before k, or npos
    while (k > 0) {
      --k;
      if (code[k] && !std::isspace(static_cast<unsigned char>(source[k]))) return k;
    }
    return std::string::npos;
  };
  auto skip_space = [&](size_t k) {
    while (k < source.size() && (!code[k] || std::isspace(static_cast<unsigned char>(source[k])))) ++k;
    return k;
  };
  std::vector<LengthOfExpression> out;
  for (size_t i = source.find("length"); i != std::string::npos; i = source.find("length", i + 1)) {
    if (!code[i] || (i > 0 && is_ident_char(source[i - 1])) || (i + 6 < source.size() && is_ident_char(source[i + 6])))
      continue;
    size_t open = skip_space(i + 6);
    if (open >= source.size() || source[open] != '(') continue;
    size_t close = skip_space(open + 1);
    if (close >= source.size() || source[close] != ')') continue;
    size_t dot = skip_space_back(i);
    if (dot != std::string::npos && source.find('\n', dot) < close) continue;  // lines must not move
    if (dot == std::string::npos || source[dot] != '.') continue;
    size_t rparen = skip_space_back(dot);
    if (rparen == std::string::npos || source[rparen] != ')' || source.find('\n', rparen) < dot) continue;
    // The matching '(' of the receiver's last ')'.
    int depth = 0;
    size_t lparen = std::string::npos;
    for (size_t k = rparen + 1; k-- > 0;) {
      if (!code[k]) continue;
      if (source[k] == ')') ++depth;
      else if (source[k] == '(' && --depth == 0) {
        lparen = k;
        break;
      }
    }
    if (lparen == std::string::npos) continue;
    LengthOfExpression e;
    e.receiver_end = rparen + 1;
    e.method_end = close + 1;
    e.at = pos[i];
    // A call or constructor: a name (or a `T[n]` array constructor) right before the '('.
    size_t before = skip_space_back(lparen);
    if (before != std::string::npos && (is_ident_char(source[before]) || source[before] == ']')) {
      size_t b = before;
      if (source[b] == ']') {  // float[2](...): back over [2] and the type name
        while (b > 0 && source[b] != '[') --b;
        b = skip_space_back(b);
        if (b == std::string::npos) continue;
      }
      while (b > 0 && is_ident_char(source[b - 1])) --b;
      e.receiver_begin = b;
      e.parenthesized = false;
    } else {
      e.receiver_begin = lparen;
      e.parenthesized = true;
    }
    // (E).length() -> (E, N): the ',' takes the place of E's ')'. f(x).length() -> (f(x), N):
    // f(x) moves one column right, so the ',' is two right of its ')'. Both on that line.
    e.comma_at = pos[rparen];
    if (!e.parenthesized) e.comma_at.column += 2;
    out.push_back(e);
  }
  return out;
}

bool rewrite_lengths_of_expressions(std::string& source, const std::vector<LengthOfExpression>& found,
                                    const std::vector<int>& lengths) {
  // Right to left, so earlier positions stay valid.
  for (size_t k = found.size(); k-- > 0;) {
    const LengthOfExpression& e = found[k];
    const std::string n = std::to_string(lengths[k]);
    const size_t span = e.method_end - e.receiver_begin;
    std::string repl;
    if (e.parenthesized) {
      // (E).length()  ->  (E, N)  padded: E keeps its columns.
      const std::string inner = source.substr(e.receiver_begin, e.receiver_end - 1 - e.receiver_begin);
      repl = inner + ", " + n + ")";
    } else {
      // f(x).length()  ->  (f(x), N)  padded: the call moves one column right.
      repl = "(" + source.substr(e.receiver_begin, e.receiver_end - e.receiver_begin) + ", " + n + ")";
    }
    if (repl.size() > span) return false;
    repl += std::string(span - repl.size(), ' ');
    source.replace(e.receiver_begin, span, repl);
  }
  return true;
}

}  // namespace fragcheck::frontend
