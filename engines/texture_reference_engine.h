// The "texture-reference" engine: for every covered pixel, the exact double-precision lookup of
// reference/texture on the coordinates the interpreter's own rasterizer produced (its captured
// fragment inputs), with implicit-LOD derivatives from the 2x2 quad's differences of those
// coordinates, as the interpreter takes them. It applies to texture cases only, whose
// TextureCaseSpec says which lookups the shader makes. judge_against_reference asks the lookup
// verifier about the pixels where the interpreter and this engine differ by more than a step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engines/engine.h"
#include "engines/texture_case_spec.h"

namespace fragcheck::engines {

/// The fragment inputs the lookups of `spec` read (coordinates and conditions).
std::vector<std::string> texture_capture_inputs(const TextureCaseSpec& spec);

/// The reference lookups on `capture` (made with texture_capture_inputs(spec)).
EngineRun run_texture_reference(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                const TextureCaseSpec& spec, const interp::FragmentCapture& capture);

/// How the interpreter's image stands against the reference sampler.
struct ReferenceJudgement {
  uint64_t compared = 0;     // covered pixels
  uint64_t within = 0;       // within one RGBA8 step
  uint64_t boundary = 0;     // off by more, but a lookup the verifier admits (fp32 rounding)
  uint64_t rejected = 0;     // off by more and not admissible (or no verifier for the target)
  int max_steps = 0;         // worst step difference over all covered pixels
  std::string first_rejected;  // "pixel (x,y): interp ... reference ..." for the report
};

/// Compares the interpreter's image with the reference's, and asks the lookup verifier
/// (reference/texture/lookup_verifier.h) about each pixel more than one step off. `capture`
/// holds the fragment inputs the lookups read (the pixels both images share).
ReferenceJudgement judge_against_reference(const scene::Scene& scene, const scene::PreparedScene& prepared,
                                           const TextureCaseSpec& spec, const interp::FragmentCapture& capture,
                                           const compare::EngineImage& interp_image, const compare::EngineImage& reference_image);


/// The registry's factory.
std::unique_ptr<Engine> make_texture_reference_engine(const EngineInfo& info);

}  // namespace fragcheck::engines
