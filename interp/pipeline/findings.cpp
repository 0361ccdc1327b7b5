#include "interp/pipeline/findings.h"

#include <algorithm>
#include <map>
#include <string>

namespace fragcheck::interp::pipeline {

namespace {

/// 1234567 -> "1,234,567".
std::string grouped(uint64_t n) {
  const std::string digits = std::to_string(n);
  std::string s;
  for (size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) s.push_back(',');
    s.push_back(digits[k]);
  }
  return s;
}

}  // namespace

void merge_check_counts(const std::vector<CheckCount>& from, std::vector<CheckCount>* into) {
  if (into->size() < from.size()) into->resize(from.size());
  for (size_t k = 0; k < from.size(); ++k) {
    CheckCount& c = (*into)[k];
    const CheckCount& f = from[k];
    c.lanes += f.lanes;
    if (f.lanes && f.first_key < c.first_key) {
      c.first_key = f.first_key;
      c.first_x = f.first_x;
      c.first_y = f.first_y;
    }
  }
}

void report_findings(const ir::Module& m, const std::vector<CheckCount>& counts, const RenderState& state,
                     DrawResult* result) {
  // Sites with the same place and wording (a check per component) are one finding.
  std::map<std::tuple<uint32_t, uint32_t, uint32_t, std::string>, CheckCount> merged;
  for (size_t k = 0; k < counts.size() && k < m.checks.size(); ++k) {
    if (!counts[k].lanes) continue;
    const ir::CheckSite& s = m.checks[k];
    CheckCount& c = merged[{s.loc.file, s.loc.line, s.loc.column, s.what}];
    std::vector<CheckCount> one{counts[k]}, into{c};
    merge_check_counts(one, &into);
    c = into[0];
  }
  const bool vertex = m.stage == ir::Stage::kVertex;
  for (const auto& [key, c] : merged) {
    const auto& [file, line, column, what] = key;
    Diagnostic d;
    d.severity = state.findings_fail ? Severity::kError : Severity::kWarning;
    d.file = m.files.empty() ? "" : m.files[std::min<size_t>(file, m.files.size() - 1)];
    d.line = int(line);
    d.column = int(column);
    // Built by appending: GCC 12's -Wrestrict misfires on chains of operator+ here.
    std::string msg = "undefined: ";
    msg += what;
    msg += " (";
    msg += grouped(c.lanes);
    msg += vertex ? (c.lanes == 1 ? " vertex" : " vertices") : (c.lanes == 1 ? " pixel" : " pixels");
    if (vertex) {
      msg += ", first at vertex ";
      msg += std::to_string(c.first_x);
    } else {
      msg += ", first at (";
      msg += std::to_string(c.first_x);
      msg += ", ";
      msg += std::to_string(c.first_y);
      msg += ")";
    }
    msg += ")";
    d.message = std::move(msg);
    result->diagnostics.push_back(std::move(d));
    ++result->findings;
  }
  if (state.findings_fail && !merged.empty()) result->ok = false;
}

}  // namespace fragcheck::interp::pipeline
