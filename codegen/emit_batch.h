// The batch emitter: turns a stage, as the interpreter prepared it (interp::CompiledStage),
// into C++ source for a kernel that runs the same body over the same slot file with the same
// execution masks, budgets and per-lane operations, so its results are the interpreter's bit
// for bit (docs/codegen.md). The source is built by codegen/host_compiler.h.
#pragma once

#include <string>

#include "interp/compiled_stage.h"
#include "ir/module.h"

namespace fragcheck::codegen {

/// Whether the body of a module that passed ir::validate() (every stage compile_stage()
/// prepares has) can be emitted: every return is inside a function scope, the one rule the
/// emitter needs that validate() does not make. False with the reason otherwise (such a body
/// is an IR bug; the interpreter would stop on a check).
bool can_generate(const ir::Module& m, std::string* why);

/// One `extern "C" int32_t <symbol>(fragcheck::interp::KernelContext*)` function for the
/// stage (interp/stage_kernel.h), commented with the GLSL source lines. Needs the preamble.
std::string emit_batch_kernel(const interp::CompiledStage& stage, const std::string& symbol);

/// The includes every emitted translation unit starts with, and the ABI marker it exports.
std::string emit_preamble();

/// A whole translation unit for a program: preamble, `fragcheck_vertex_kernel` and
/// `fragcheck_fragment_kernel`.
std::string emit_program_source(const interp::CompiledStage& vertex, const interp::CompiledStage& fragment);

}  // namespace fragcheck::codegen
