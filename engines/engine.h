// One interface for everything that turns a prepared scene into an image fragcheck compares:
// the evaluators of fragcheck's own IR (the interpreter, and the cpp engine's compiled kernels
// on the same renderer), GL implementations (Mesa's llvmpipe and softpipe through
// reference/gl_renderer.h), and the independent oracles (analytic Phong, the exact texture
// sampler). registry.h lists them all, so `--engines` validation, the default set, the help
// text and the test runners read one table; adding an engine is one class and one table row.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compare/image.h"
#include "interp/renderer.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

namespace fragcheck::engines {

struct TextureCaseSpec;  // engines/texture_case_spec.h

/// What one engine produced for a scene: an image with its coverage, or why there is none.
struct EngineRun {
  std::string name;    // "interp", "mesa-llvmpipe", "phong", "phong-raycast", ...
  std::string detail;  // GL renderer string, settings, what the oracle evaluated
  bool ok = false;
  std::string error;   // why the engine produced no image
  compare::EngineImage image;
  // Wall times, milliseconds. setup: what precedes compiling (context, scene preparation);
  // render: the draw (or the oracle's evaluation); readback: getting the pixels out.
  double setup_ms = 0, compile_ms = 0, render_ms = 0, readback_ms = 0, total_ms = 0;
  /// Evaluators: the undefined operations the run found (--ub warn), as warnings.
  Diagnostics findings;
};

/// Everything an engine is given. The scene is prepared once for all engines (the same shader
/// texts, uniform values and texels); oracles that recompute pixels from the interpreter's own
/// fragment inputs find them in `capture`.
struct EngineInput {
  const scene::Scene& scene;
  const scene::PreparedScene& prepared;
  int threads = 0;  // evaluators' render threads (0 = one per core)
  /// The interpreter's record of the fragment inputs that Engine::capture_inputs named, for the
  /// same pixels the evaluators draw (rendering is deterministic); nullptr when none was made.
  const interp::FragmentCapture* capture = nullptr;
  /// Texture conformance cases only: the lookups the fragment shader writes to its output.
  const TextureCaseSpec* texture_case = nullptr;
};

enum class EngineKind : uint8_t {
  kEvaluator,  // runs fragcheck's IR on its renderer: these also render scenes and run test files
  kGl,         // a GL implementation (Mesa)
  kOracle,     // an independent model in double (analytic Phong, exact texture sampling)
};

/// A registry row: what `--help`, `--engines` and the runners know before making the engine.
struct EngineInfo {
  std::string name;
  std::string summary;  // one line for --help and the docs
  EngineKind kind = EngineKind::kOracle;
  bool in_default_set = false;  // `compare` runs it when no --engines are given and it applies
};

class Engine {
 public:
  explicit Engine(EngineInfo info) : info_(std::move(info)) {}
  virtual ~Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  const EngineInfo& info() const { return info_; }
  const std::string& name() const { return info_.name; }

  /// Whether the engine can render `in`; when not, `why` says what the scene lacks.
  virtual bool applies(const EngineInput& in, std::string* why) const = 0;
  /// Fragment shader inputs this engine reads from EngineInput::capture (empty: none).
  virtual std::vector<std::string> capture_inputs(const EngineInput& in) const { return {}; }
  /// Renders `in`. A bad scene, shader or failing implementation is an EngineRun with `error`
  /// set, never an exception (internal errors excepted).
  virtual EngineRun run(const EngineInput& in) = 0;
  /// Evaluators only: the compiled kernels the renderer runs instead of interpreting the IR
  /// (nullptr: interpret).
  virtual const interp::KernelProvider* kernels() const { return nullptr; }

 protected:
  /// An EngineRun named after this engine that failed with `error`.
  EngineRun failed(const std::string& error) const {
    EngineRun r;
    r.name = name();
    r.error = error;
    return r;
  }

 private:
  EngineInfo info_;
};

}  // namespace fragcheck::engines
