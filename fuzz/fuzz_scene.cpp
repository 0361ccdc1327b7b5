// Fuzz target: a scene file through the loader and the preparation (shaders read and
// compiled, uniforms flattened, textures loaded and mipmapped); small scenes are drawn too.
// The scene sits in a scratch directory that holds the example shaders and texture, so seeds
// from examples/ resolve their relative paths.
#include <filesystem>
#include <string>

#include "engines/evaluator_engine.h"
#include "fuzz_input.h"
#include "interp/framebuffer.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  static const bool copied = [] {
    namespace fs = std::filesystem;
    const fs::path src = FRAGCHECK_SOURCE_DIR "/examples";
    for (const char* f : {"phong/phong.vert", "phong/phong.frag", "seed/diffuse.vert", "seed/diffuse.frag",
                          "seed/checker.png", "gouraud/gouraud.vert", "gouraud/gouraud.frag"}) {
      std::error_code ec;
      fs::copy_file(src / f, fs::path(fuzz::scratch_dir()) / fs::path(f).filename(),
                    fs::copy_options::overwrite_existing, ec);
    }
    return true;
  }();
  (void)copied;
  const std::string path = fuzz::write_scratch("scene.json", data, size);
  scene::Scene s;
  Diagnostics diags;
  if (!scene::load_scene(path, &s, &diags)) return 0;
  scene::PreparedScene prepared;
  if (!scene::prepare_scene(s, &prepared, &diags)) return 0;
  if (uint64_t(s.width) * uint64_t(s.height) > 64 * 64 || s.vertex_count > 20000) return 0;
  interp::Framebuffer fb;
  engines::draw_with_interpreter(s, prepared, 1, nullptr, &fb);
  return 0;
}
