#include "conformance/texture_cases/format.h"

#include "conformance/texture_cases/run_cases.h"

namespace fragcheck::conformance::texture_cases {

namespace {

class TextureCaseFormat : public TestFormat {
 public:
  std::string_view name() const override { return "texture"; }
  std::string_view description() const override { return "texture case .json files"; }
  bool accepts(const std::string& path) const override { return path.ends_with(".json"); }
  bool list_cases(const std::string& file, std::vector<std::string>* names, std::string* error) const override {
    std::vector<TextureCase> cases;
    if (!expand_texture_case_file(file, &cases, error)) return false;
    for (const TextureCase& c : cases) names->push_back(c.name);
    return true;
  }
  std::vector<CaseResult> run(const std::vector<std::string>& files, const RunOptions& options) override {
    TextureRunOptions o;
    static_cast<RunOptions&>(o) = options;
    return run_texture_case_files(files, o, &rows_);
  }
  bool has_details() const override { return true; }
  bool write_details(const std::string& path, std::string* error) const override {
    return write_texture_results(path, rows_, error);
  }

 private:
  std::vector<TextureCaseRow> rows_;
};

}  // namespace

std::unique_ptr<TestFormat> make_format() { return std::make_unique<TextureCaseFormat>(); }

}  // namespace fragcheck::conformance::texture_cases
