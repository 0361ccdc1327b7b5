// How the oracles that call reference/texture (the Phong oracle's diffuse texture, the
// texture-reference engine) hand it a prepared texture: the reference sampler has its own
// spelling of filters, wraps, compare functions and formats, since it shares no code with the
// sampler it checks. One translation, used by both.
#pragma once

#include <cstddef>

#include "reference/texture/sampler.h"
#include "reference/texture/sampler2d.h"
#include "scene/prepared_scene.h"
#include "texture/texture.h"

namespace fragcheck::engines {

reference::Filter to_reference(texture::Filter f);
reference::Wrap to_reference(texture::Wrap w);
reference::CompareFunc to_reference(texture::CompareFunc f);

/// `w` x `h` x `depth` texels of a prepared level starting at texel `first`, in the reference
/// sampler's storage (8-bit formats as bytes, float formats as floats, binary16 decoded
/// exactly). Throws std::invalid_argument for integer formats, which the reference sampler does
/// not have, and for a level holding fewer texels than asked for.
reference::TextureLevel to_reference_level(const scene::PreparedLevel& level, texture::TexelFormat format,
                                           size_t first, int w, int h, int depth);

}  // namespace fragcheck::engines
