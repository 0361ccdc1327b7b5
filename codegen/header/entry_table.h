// An optional table of word-level entry points in an emitted header (`emit-cpp
// --entry-table`): for each generated function, a wrapper that reads its inputs and uniforms
// as 32-bit words in the function module's interface order, calls the typed function and
// writes its outputs as words. Differential tests call every function through it with the
// same words they give the interpreter.
#pragma once

#include <string>
#include <vector>

#include "codegen/header/function_emitter.h"

namespace fragcheck::codegen::header {

/// `namespace entries { struct Entry {...}; inline void entry_0(...); inline constexpr Entry
/// kAll[] = {...}; }`, to be placed inside the header's namespace after the functions.
std::string emit_entry_table(const std::vector<const ir::FunctionModule*>& functions, const EmitContext& ctx);

/// The uniforms an entry reads, in word order: the module's non-sampler uniforms.
std::vector<const ir::InterfaceVar*> entry_uniforms(const ir::FunctionModule& f);

}  // namespace fragcheck::codegen::header
