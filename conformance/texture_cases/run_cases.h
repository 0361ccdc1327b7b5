// Running the texture conformance set (conformance/cases/texture, docs/texture-conformance.md).
// Each case (case_file.h) runs on the interpreter (or the cpp engine), the exact reference
// sampler on the interpreter's own fragment inputs ("texture-reference"), softpipe and llvmpipe
// (exactness switches off and on), and is judged: interp vs reference within one RGBA8 step on
// every covered pixel (lookups on an exact filter/level/texel boundary that the lookup verifier
// accepts are allowed and counted), interp vs softpipe within one step on >= 99.9% of covered
// pixels; llvmpipe agreement is recorded, not judged.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "conformance/case_result.h"
#include "conformance/texture_cases/case_file.h"
#include "engines/texture_reference_engine.h"

namespace fragcheck::conformance::texture_cases {

struct EngineAgreement {
  std::string engine;
  bool ran = false;
  std::string error;         // why it did not run
  uint64_t compared = 0, within = 0;
  int max_steps = 0;
  double fraction() const { return compared ? double(within) / double(compared) : 1.0; }
};

/// One row of the results table.
struct TextureCaseRow {
  std::string name;
  Outcome outcome = Outcome::kPass;
  std::string reason;
  engines::ReferenceJudgement reference;
  std::vector<EngineAgreement> engines;  // mesa-softpipe, mesa-llvmpipe, mesa-llvmpipe-exact
  bool softpipe_judged = true;           // false when the case says softpipe follows another rule
  double ms = 0;
};

/// Every runner's options (kernels set: the cpp engine replaces interp), and whether the Mesa
/// engines run too.
struct TextureRunOptions : RunOptions {
  bool mesa = true;  // false: interp and texture-reference only
};

/// Runs every case of every file: one renderer per Mesa engine for the whole run.
std::vector<CaseResult> run_texture_case_files(const std::vector<std::string>& files,
                                                           const TextureRunOptions& opts,
                                                           std::vector<TextureCaseRow>* rows);

/// The per-case table: Markdown when `path` ends in .md, else JSON.
bool write_texture_results(const std::string& path, const std::vector<TextureCaseRow>& rows, std::string* error);

}  // namespace fragcheck::conformance::texture_cases
