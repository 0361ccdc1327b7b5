// Fuzz target: a piglit .shader_test through the parser and the runner (requirements,
// shaders, uniforms, draws, probes) on the interpreter.
#include "conformance/piglit/runner.h"
#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  if (size > (256u << 10)) return 0;
  const std::string path = fuzz::write_scratch("case.shader_test", data, size);
  conformance::RunOptions opts;
  opts.threads = 1;
  const conformance::CaseResult r = conformance::run_piglit_file(path, opts);
  // FRAGCHECK_FUZZ_VERBOSE=1 shows what each replayed input did (a seed that only fails to
  // parse exercises little).
  if (std::getenv("FRAGCHECK_FUZZ_VERBOSE"))
    std::fprintf(stderr, "%s: %s\n", conformance::outcome_name(r.outcome), r.reason.substr(0, 200).c_str());
  return 0;
}
