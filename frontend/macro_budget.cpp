// check_macro_budget (macro_budget.h).
#include "frontend/macro_budget.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string_view>
#include <vector>

namespace fragcheck::frontend {

namespace {

constexpr double kHuge = 1e300;  // bounds saturate here instead of overflowing to inf

double sat(double x) { return std::min(x, kHuge); }

struct Token {
  std::string_view text;
  uint32_t line = 0, column = 0;
  bool ident = false;
};

struct Macro {
  bool function = false;
  std::vector<std::string_view> params;
  std::vector<Token> body;
};

/// A bound linear in the arguments' bounds: c0 + sum c[k] * arg[k] tokens.
struct Form {
  double c0 = 0;
  std::vector<double> c;

  void add(const Form& o, double scale = 1.0) {
    c0 = sat(c0 + scale * o.c0);
    if (c.size() < o.c.size()) c.resize(o.c.size(), 0.0);
    for (size_t k = 0; k < o.c.size(); ++k) c[k] = sat(c[k] + scale * o.c[k]);
  }
};

/// The source's logical lines as tokens: comments removed, backslash-newlines joined, each
/// token with its line and column in the original text.
std::vector<std::vector<Token>> tokenize(const std::string& s) {
  std::vector<std::vector<Token>> lines(1);
  uint32_t line = 1, column = 1;
  size_t i = 0;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < s.size(); ++k, ++i) {
      if (s[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
  };
  while (i < s.size()) {
    const char ch = s[i];
    if (ch == '\\' && i + 1 < s.size() && (s[i + 1] == '\n' || (s[i + 1] == '\r' && i + 2 < s.size() && s[i + 2] == '\n'))) {
      advance(s[i + 1] == '\r' ? 3 : 2);  // a continuation: the logical line goes on
      continue;
    }
    if (ch == '\n') {
      lines.emplace_back();
      advance(1);
      continue;
    }
    if (ch == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') advance(1);
      continue;
    }
    if (ch == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      advance(2);
      while (i < s.size() && !(s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/')) {
        // A block comment spanning lines still ends the logical line, as for glslang.
        if (s[i] == '\n') lines.emplace_back();
        advance(1);
      }
      advance(2);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(ch))) {
      advance(1);
      continue;
    }
    Token t;
    t.line = line;
    t.column = column;
    size_t n = 1;
    if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
      while (i + n < s.size() && (std::isalnum(static_cast<unsigned char>(s[i + n])) || s[i + n] == '_')) ++n;
      t.ident = true;
    } else if (std::isdigit(static_cast<unsigned char>(ch)) || (ch == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      while (i + n < s.size() && (std::isalnum(static_cast<unsigned char>(s[i + n])) || s[i + n] == '.')) ++n;
    } else if (ch == '#' && i + 1 < s.size() && s[i + 1] == '#') {
      n = 2;
    }
    t.text = std::string_view(s).substr(i, n);
    lines.back().push_back(t);
    advance(n);
  }
  return lines;
}

class Estimator {
 public:
  explicit Estimator(std::map<std::string_view, std::vector<Macro>> macros) : macros_(std::move(macros)) {}

  /// The bound of the element at `*i` of [*i, end) (a token, or a macro use with its
  /// arguments), with `params` the enclosing macro's parameters; advances *i past it and names
  /// the macro used, if any.
  Form element(const Token*& i, const Token* end, const std::vector<std::string_view>& params,
               std::string_view* used = nullptr) {
    const Token& t = *i++;
    Form f;
    if (!t.ident) {
      f.c0 = 1;
      return f;
    }
    for (size_t k = 0; k < params.size(); ++k)
      if (params[k] == t.text) {
        f.c.assign(params.size(), 0.0);
        f.c[k] = 1;
        return f;
      }
    auto it = macros_.find(t.text);
    if (it == macros_.end() || active_.count(t.text)) {  // not a macro, or not re-expanded
      f.c0 = 1;
      return f;
    }
    if (used) *used = t.text;
    // The function-like macro this use applies to arguments: the macro itself, or the one an
    // object-like macro's expansion ends with (rescanning joins it with the '(' after).
    std::string_view fn;
    double before = 0;  // tokens of an object-like expansion ahead of its trailing function
    bool function = false;
    for (const Macro& m : it->second) function = function || m.function;
    if (function) {
      fn = t.text;
    } else {
      const Tail tail = tail_of(t.text);
      if (!tail.function.empty() && i < end && i->text == "(") {
        fn = tail.function;
        before = tail.size - 1;
      } else {
        f.c0 = object_size(t.text);
        return f;
      }
    }
    if (!(i < end && i->text == "(")) {  // a function-like name without arguments stays a name
      f.c0 = 1 + before;
      return f;
    }
    // The arguments: balanced parentheses, split at top-level commas.
    std::vector<std::pair<const Token*, const Token*>> args;
    const Token* start = i + 1;
    int depth = 0;
    const Token* close = nullptr;
    for (const Token* j = i; j < end; ++j) {
      if (j->text == "(") {
        ++depth;
      } else if (j->text == ")") {
        if (--depth == 0) {
          args.push_back({start, j});
          close = j;
          break;
        }
      } else if (j->text == "," && depth == 1) {
        args.push_back({start, j});
        start = j + 1;
      }
    }
    if (!close) {  // unterminated here: the name alone
      f.c0 = 1 + before;
      return f;
    }
    i = close + 1;
    f.c0 = before;
    const Form body = function_form(fn);
    for (size_t k = 0; k < args.size() && k < body.c.size(); ++k) {
      if (body.c[k] == 0) continue;
      f.add(sequence(args[k].first, args[k].second, params), body.c[k]);
    }
    f.c0 = sat(f.c0 + body.c0);
    return f;
  }

  Form sequence(const Token* b, const Token* e, const std::vector<std::string_view>& params) {
    Form f;
    while (b < e) f.add(element(b, e, params));
    return f;
  }

 private:
  struct Tail {
    double size = 0;
    std::string_view function;  // the function-like macro the expansion ends with, if any
  };

  double object_size(std::string_view name) { return tail_of(name).size; }

  Tail tail_of(std::string_view name) {
    if (auto it = tails_.find(name); it != tails_.end()) return it->second;
    Tail t;
    active_.insert(name);
    for (const Macro& m : macros_[name]) {
      if (m.function) continue;
      const Form f = sequence(m.body.data(), m.body.data() + m.body.size(), {});
      t.size = std::max(t.size, std::max(f.c0, 1.0));
      if (!m.body.empty() && m.body.back().ident) {
        auto last = macros_.find(m.body.back().text);
        if (last != macros_.end() && !active_.count(last->first)) {
          for (const Macro& l : last->second)
            if (l.function) t.function = last->first;
          if (t.function.empty()) {
            const Tail inner = tail_of(last->first);
            if (!inner.function.empty()) t.function = inner.function;
          }
        }
      }
    }
    active_.erase(name);
    tails_[name] = t;
    return t;
  }

  Form function_form(std::string_view name) {
    if (auto it = forms_.find(name); it != forms_.end()) return it->second;
    Form best;
    active_.insert(name);
    for (const Macro& m : macros_[name]) {
      if (!m.function) continue;
      Form f = sequence(m.body.data(), m.body.data() + m.body.size(), m.params);
      f.c.resize(m.params.size(), 0.0);
      best.c0 = std::max(best.c0, f.c0);
      if (best.c.size() < f.c.size()) best.c.resize(f.c.size(), 0.0);
      for (size_t k = 0; k < f.c.size(); ++k) best.c[k] = std::max(best.c[k], f.c[k]);
    }
    active_.erase(name);
    forms_[name] = best;
    return best;
  }

  std::map<std::string_view, std::vector<Macro>> macros_;
  std::map<std::string_view, Tail> tails_;
  std::map<std::string_view, Form> forms_;
  std::set<std::string_view> active_;  // macros being expanded: not re-expanded inside
};

}  // namespace

MacroBudgetResult check_macro_budget(const std::string& source, double max_tokens) {
  MacroBudgetResult r;
  if (source.find("#define") == std::string::npos && source.find("# define") == std::string::npos) {
    r.expanded_tokens = double(source.size());  // at most one token per byte
    return r;
  }
  const std::vector<std::vector<Token>> lines = tokenize(source);
  std::map<std::string_view, std::vector<Macro>> macros;
  std::vector<const std::vector<Token>*> text;  // lines outside directives, and #if operands
  std::vector<Token> flat;
  for (const std::vector<Token>& l : lines) {
    if (l.empty()) continue;
    if (l[0].text != "#") {
      flat.insert(flat.end(), l.begin(), l.end());
      continue;
    }
    if (l.size() >= 3 && l[1].text == "define" && l[2].ident) {
      Macro m;
      size_t k = 3;
      // Function-like when '(' follows the name with no space between.
      if (k < l.size() && l[k].text == "(" && l[k].line == l[2].line &&
          l[k].column == l[2].column + uint32_t(l[2].text.size())) {
        m.function = true;
        for (++k; k < l.size() && l[k].text != ")"; ++k)
          if (l[k].ident) m.params.push_back(l[k].text);
        ++k;
      }
      if (k < l.size()) m.body.assign(l.begin() + long(k), l.end());
      macros[l[2].text].push_back(std::move(m));
    } else if (l.size() >= 2 && (l[1].text == "if" || l[1].text == "elif")) {
      text.push_back(&l);
    }
  }
  Estimator est(std::move(macros));
  auto run = [&](const Token* b, const Token* e) {
    while (b < e && r.ok) {
      const Token* at = b;
      std::string_view used;
      const Form f = est.element(b, e, {}, &used);
      r.expanded_tokens = sat(r.expanded_tokens + f.c0);
      if (r.expanded_tokens > max_tokens) {
        r.ok = false;
        r.line = at->line;
        r.column = at->column;
        r.macro = std::string(used);
        r.macro_tokens = f.c0;
      }
    }
  };
  run(flat.data(), flat.data() + flat.size());
  for (const std::vector<Token>* l : text) run(l->data() + 2, l->data() + l->size());
  return r;
}

}  // namespace fragcheck::frontend
