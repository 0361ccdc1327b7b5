// The texture conformance set (conformance/cases/texture, docs/texture-conformance.md): a case
// file is a scene plus a "texture_case" section saying which lookup the fragment shader writes
// straight to its output, and a "variants" matrix that expands the file into many named cases.
// Each case runs on the interpreter, the exact reference sampler on the interpreter's own
// fragment inputs ("texture-reference"), softpipe and llvmpipe (exactness switches off and on),
// and is judged by the criteria of issue 4: interp vs reference within one RGBA8 step on every
// covered pixel (lookups on an exact filter/level/texel boundary that the lookup verifier
// accepts are allowed and counted), interp vs softpipe within one step on >= 99.9% of covered
// pixels; llvmpipe agreement is recorded, not judged.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "conformance/case_result.h"
#include "compare/metrics.h"
#include "harness/engines.h"
#include "texture/texel_format.h"

namespace fragcheck::harness {

/// A number the lookup takes (bias, explicit LOD, a gradient): literal values, or a uniform of
/// the scene ("u_bias", "u_lods[2]" for an array element), so that variants can change it.
struct LookupValue {
  std::string uniform;  // empty: `values` holds the literal
  int index = -1;       // array element, or -1
  std::vector<double> values;
};

/// The lookup applies to pixels whose `input` component lies in [ge, lt) (divergent control
/// flow: the shader picks a lookup per pixel with the same comparison, in fp32).
struct LookupCondition {
  std::string input;
  int component = 0;
  double ge = -1e300, lt = 1e300;
};

/// One lookup as the shader writes it: texture2D / texture / textureProj / textureLod /
/// textureGrad / textureOffset... on the fragment input `coord` taken as it is.
struct TextureLookup {
  enum class Lod { kImplicit, kBias, kLod, kGrad };
  std::string coord;  // fragment input holding the coordinate
  int proj = 0;       // 0, or 3 / 4: a projective lookup dividing by the 3rd / 4th component
  bool has_coord_add = false;
  LookupValue coord_add;  // the shader passes coord + this (added in fp32, as the shader does)
  Lod lod = Lod::kImplicit;
  LookupValue bias, lod_value, dpdx, dpdy;
  bool has_offset = false;
  std::array<int, 2> offset{0, 0};  // ES3 texel offset (textureOffset & co.)
  std::optional<LookupCondition> when;
};

struct TextureCaseSpec {
  std::string description;
  std::string sampler;
  texture::TextureTarget target = texture::TextureTarget::k2D;
  std::vector<TextureLookup> lookups;  // the first whose condition holds applies
  /// Non-empty: softpipe is known to follow another rule here (the reason, documented in
  /// docs/texture-conformance.md); its agreement is recorded but is not a pass criterion.
  std::string softpipe_differs;
  /// Completeness cases: the reference must return (0,0,0,1) on every pixel (kIncomplete) or
  /// not (kComplete), else the case fails: the case's texture is not what its name says.
  enum class Expect { kAny, kComplete, kIncomplete } expect = Expect::kAny;
};

/// One expanded case: its deterministic name (file stem, then dimension=value per variant
/// dimension in file order), the scene JSON with the variant's overrides applied, its spec.
struct TextureCase {
  std::string name;
  std::string file;
  nlohmann::json scene;
  TextureCaseSpec spec;
};

/// Reads a case file and expands its variant matrix. Errors name the file and the field.
bool expand_texture_case_file(const std::string& path, std::vector<TextureCase>* out, std::string* error);
bool parse_texture_case_spec(const nlohmann::json& j, TextureCaseSpec* out, std::string* error);

/// Sets `value` at a dotted path ("samplers.s.min_filter", "uniforms.u_scale",
/// "geometry.attributes.texcoord.data.3"), creating objects on the way.
bool set_dotted(nlohmann::json* root, const std::string& path, const nlohmann::json& value, std::string* error);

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

/// The fragment inputs the lookups of `spec` read (coordinates and conditions).
std::vector<std::string> texture_capture_inputs(const TextureCaseSpec& spec);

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
  conformance::Outcome outcome = conformance::Outcome::kPass;
  std::string reason;
  ReferenceJudgement reference;
  std::vector<EngineAgreement> engines;  // mesa-softpipe, mesa-llvmpipe, mesa-llvmpipe-exact
  bool softpipe_judged = true;           // false when the case says softpipe follows another rule
  double ms = 0;
};

struct TextureRunOptions {
  int threads = 1;
  double mesa_timeout_s = 60;
  bool mesa = true;  // false: interp and texture-reference only
  const interp::KernelProvider* kernels = nullptr;  // set: the cpp engine replaces interp
};

/// Runs every case of every file: one renderer per Mesa engine for the whole run.
std::vector<conformance::CaseResult> run_texture_case_files(const std::vector<std::string>& files,
                                                           const TextureRunOptions& opts,
                                                           std::vector<TextureCaseRow>* rows);

/// The per-case table: Markdown when `path` ends in .md, else JSON.
bool write_texture_results(const std::string& path, const std::vector<TextureCaseRow>& rows, std::string* error);

}  // namespace fragcheck::harness
