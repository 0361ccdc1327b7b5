// What both stages of a draw do around an executor: bind it to the draw (its uniforms, its
// textures and the rules of its API, the stage's compiled kernel), and turn what it throws into
// a diagnostic. One place for both, so the vertex and the fragment stage report alike.
#pragma once

#include <string>

#include "base/diagnostic.h"
#include "interp/executor.h"
#include "interp/policy.h"
#include "interp/renderer.h"

namespace fragcheck::interp::pipeline {

/// Binds `ex` (running module `m`) to the draw: the stage's kernel (nullptr: interpreted), the
/// uniforms `call` supplies by name (the others keep their zeros) and the texture units.
void bind_stage(StageExecutor& ex, const ir::Module& m, const DrawCall& call, const RenderState& state,
                StageKernelFn kernel);

/// A runtime error in user code (a budget ran out) at its line in the shader's source.
Diagnostic runtime_diagnostic(const ir::Module& m, const RuntimeError& e);

/// An error without a source location, reported on the module's first file: a failed
/// internal check caught on the way out of a stage, or a kernel the provider could not make.
Diagnostic module_error(const ir::Module& m, std::string message);

}  // namespace fragcheck::interp::pipeline
