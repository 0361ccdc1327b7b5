// One differential run of a generated shader: a 16x16 full-screen quad drawn on every engine
// asked for, each judged per pixel against the precision tables' bounds (spec_check/), so
// that only a result the spec does not allow counts as a disagreement. An engine that fails
// where another draws (a compile error in one, a crash of the driver) is one too.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engines/engine.h"
#include "fuzz_diff/shader_ast.h"

namespace fragcheck::fuzz_diff {

struct Outcome {
  bool disagreement = false;
  /// What disagreed, stable across reductions of the same bug: "mesa-softpipe outside",
  /// "interp failed", ...
  std::string kind;
  std::string detail;  // the first pixels outside, or the failing engine's message
  bool judged = false;  // some pixel was bounded (the bounds said something)
};

class Differential {
 public:
  /// `engines`: registry names ("interp", "cpp", "mesa-softpipe", "mesa-llvmpipe"); `work_dir`
  /// receives the shaders and scene of each run.
  Differential(const std::vector<std::string>& engines, std::string work_dir, double mesa_timeout_s = 30);
  ~Differential();
  /// False with `error` when an engine name is unknown.
  bool ok(std::string* error) const;
  Outcome run(const ShaderProgram& p);

 private:
  std::vector<std::unique_ptr<engines::Engine>> engines_;
  std::string work_dir_, error_;
};

}  // namespace fragcheck::fuzz_diff
