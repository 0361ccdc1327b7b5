#include "conformance/piglit/format.h"

#include "conformance/piglit/runner.h"

namespace fragcheck::conformance::piglit {

namespace {

class PiglitFormat : public TestFormat {
 public:
  std::string_view name() const override { return "piglit"; }
  std::string_view description() const override { return "piglit .shader_test files"; }
  bool accepts(const std::string& path) const override { return path.ends_with(".shader_test"); }
  bool list_cases(const std::string& file, std::vector<std::string>* names, std::string*) const override {
    names->push_back(piglit_case_name(file));  // one case a file; its sections are read when it runs
    return true;
  }
  std::vector<CaseResult> run(const std::vector<std::string>& files, const RunOptions& options) override {
    std::vector<CaseResult> all;
    for (const std::string& f : files) {
      all.push_back(run_piglit_file(f, options));
      if (options.file_done) options.file_done(f);
    }
    return all;
  }
};

}  // namespace

std::unique_ptr<TestFormat> make_format() { return std::make_unique<PiglitFormat>(); }

}  // namespace fragcheck::conformance::piglit
