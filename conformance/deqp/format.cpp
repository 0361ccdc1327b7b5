#include "conformance/deqp/format.h"

#include "conformance/deqp/runner.h"

namespace fragcheck::conformance::deqp {

namespace {

class DeqpFormat : public TestFormat {
 public:
  std::string_view name() const override { return "deqp"; }
  std::string_view description() const override { return "dEQP shader-library .test files"; }
  bool accepts(const std::string& path) const override { return path.ends_with(".test"); }
  bool list_cases(const std::string& file, std::vector<std::string>* names, std::string* error) const override {
    return list_deqp_cases(file, names, error);
  }
  std::vector<CaseResult> run(const std::vector<std::string>& files, const RunOptions& options) override {
    std::vector<CaseResult> all;
    for (const std::string& f : files) {
      std::vector<CaseResult> r = run_deqp_file(f, options);
      all.insert(all.end(), r.begin(), r.end());
      if (options.file_done) options.file_done(f);
    }
    return all;
  }
};

}  // namespace

std::unique_ptr<TestFormat> make_format() { return std::make_unique<DeqpFormat>(); }

}  // namespace fragcheck::conformance::deqp
