// Fuzz target: a fragment shader's source through the frontend (glslang, the macro bound,
// lowering), the IR passes and one interpreted 2x2 quad. Small limits keep each input fast;
// the work must end in a diagnostic or an image, never a crash or a sanitizer report.
#include <string>

#include "frontend/frontend.h"
#include "fuzz_input.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace {

const char* kVertex100 = "attribute vec4 position;\nvoid main() { gl_Position = position; }\n";
const char* kVertex300 = "#version 300 es\nin vec4 position;\nvoid main() { gl_Position = position; }\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  const std::string fs(reinterpret_cast<const char*>(data), size);
  frontend::CompileOptions opts;
  opts.max_source_bytes = 64 << 10;
  opts.max_registers = 1u << 12;
  opts.max_statements = 1u << 14;
  opts.max_expanded_tokens = double(1u << 16);
  const char* vs = fs.find("#version 300") != std::string::npos ? kVertex300 : kVertex100;
  frontend::BuildResult b = frontend::build_program({vs, "fuzz.vert"}, {fs, "fuzz.frag"}, opts);
  if (!b.ok()) return 0;
  interp::Program program(std::move(b.vertex), std::move(b.fragment));
  interp::UniformStore store(program);
  interp::DrawCall call;
  call.uniforms = &store;
  call.attribs = {{"position", 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1}}};
  call.count = 6;
  interp::Framebuffer fb(2, 2, program.draw_buffer_count());
  interp::RenderState state;
  state.threads = 1;
  state.budget.max_loop_iterations = 1000;
  state.budget.max_instructions = 1u << 20;
  interp::draw(program, call, state, fb);
  return 0;
}
