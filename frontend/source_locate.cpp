#include "frontend/source_locate.h"

#include <cctype>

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
