// A linked vertex+fragment program ready to run: the two IR modules, each compiled once into
// the interpreter's compact instruction array, and the merged list of uniforms.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ir/module.h"

namespace fragcheck::interp {

struct CompiledStage;  // interp/compiled_stage.h

/// A uniform visible to the program (merged over both stages by name).
struct ProgramUniform {
  std::string name;
  ir::Type type;
  bool used = false;  // read by a stage after DCE
};

class Program {
 public:
  Program(ir::Module vertex, ir::Module fragment);
  ~Program();
  Program(Program&&) noexcept;
  Program& operator=(Program&&) noexcept;

  const ir::Module& vertex() const { return vertex_; }
  const ir::Module& fragment() const { return fragment_; }
  const CompiledStage& compiled_vertex() const { return *cvertex_; }
  const CompiledStage& compiled_fragment() const { return *cfragment_; }
  const std::vector<ProgramUniform>& uniforms() const { return uniforms_; }
  const ProgramUniform* find_uniform(const std::string& name) const;
  /// Number of draw buffers the fragment stage writes (gl_FragData / ES3 outputs), at least 1.
  int draw_buffer_count() const { return draw_buffers_; }

 private:
  void repoint_compiled_stages();

  ir::Module vertex_, fragment_;
  std::unique_ptr<CompiledStage> cvertex_, cfragment_;
  std::vector<ProgramUniform> uniforms_;
  int draw_buffers_ = 1;
};

}  // namespace fragcheck::interp
