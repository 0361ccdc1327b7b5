// Fuzz target: a dEQP shader-library .test file through the parser, the case expansion and
// the runner (compile, link, draw, check) on the interpreter.
#include "conformance/deqp/runner.h"
#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  if (size > (256u << 10)) return 0;
  const std::string path = fuzz::write_scratch("case.test", data, size);
  conformance::RunOptions opts;
  opts.threads = 1;
  const std::vector<conformance::CaseResult> results = conformance::run_deqp_file(path, opts);
  if (std::getenv("FRAGCHECK_FUZZ_VERBOSE"))
    for (const conformance::CaseResult& r : results)
      std::fprintf(stderr, "%s %s: %s\n", r.name.c_str(), conformance::outcome_name(r.outcome), r.reason.substr(0, 200).c_str());
  return 0;
}
