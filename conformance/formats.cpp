// The format list and the file dispatch (formats.h).
#include "conformance/formats.h"

#include <algorithm>
#include <map>

#include "conformance/deqp/format.h"
#include "conformance/piglit/format.h"
#include "conformance/texture_cases/format.h"

namespace fragcheck::conformance {

std::vector<std::unique_ptr<TestFormat>> make_formats() {
  std::vector<std::unique_ptr<TestFormat>> f;
  f.push_back(deqp::make_format());
  f.push_back(piglit::make_format());
  f.push_back(texture_cases::make_format());
  return f;
}

TestFormat* format_for(const std::string& path, const std::vector<std::unique_ptr<TestFormat>>& formats) {
  for (const auto& f : formats)
    if (f->accepts(path)) return f.get();
  return nullptr;
}

std::string unknown_format_reason(const std::vector<std::unique_ptr<TestFormat>>& formats) {
  std::string known;
  for (const auto& fmt : formats) known += (known.empty() ? "" : ", ") + std::string(fmt->description());
  return "unknown test file kind (expected " + known + ")";
}

std::vector<CaseResult> run_test_files(const std::vector<std::string>& files, const RunOptions& options,
                                       const std::vector<std::unique_ptr<TestFormat>>& formats) {
  // Each format runs all its files in one call, so that state a format keeps across files
  // (the texture cases' Mesa workers) is made once.
  std::vector<std::vector<std::string>> per_format(formats.size());
  std::vector<CaseResult> unknown;
  for (const std::string& f : files) {
    auto it = std::find_if(formats.begin(), formats.end(), [&](const auto& fmt) { return fmt->accepts(f); });
    if (it != formats.end()) {
      per_format[size_t(it - formats.begin())].push_back(f);
      continue;
    }
    CaseResult r;
    r.file = f;
    r.name = f;
    r.outcome = Outcome::kFail;
    r.reason = unknown_format_reason(formats);
    unknown.push_back(r);
  }
  std::vector<CaseResult> all = std::move(unknown);
  for (size_t k = 0; k < formats.size(); ++k) {
    if (per_format[k].empty()) continue;
    std::vector<CaseResult> r = formats[k]->run(per_format[k], options);
    all.insert(all.end(), r.begin(), r.end());
  }
  std::map<std::string, size_t> position;
  for (size_t k = 0; k < files.size(); ++k) position.emplace(files[k], k);
  std::stable_sort(all.begin(), all.end(),
                   [&](const CaseResult& a, const CaseResult& b) { return position[a.file] < position[b.file]; });
  return all;
}

}  // namespace fragcheck::conformance
