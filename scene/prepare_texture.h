// A scene sampler's texture made ready for every engine (prepared_scene.cpp calls this for
// each live sampler): the target and format checked against the shader's sampler type, the
// texels read from files or generated from a pattern, every level in glTexImage layout, and
// levels 1..n generated when the min filter is mipmapped and the scene gives none.
#pragma once

#include <string>
#include <vector>

#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "scene/fields.h"
#include "ir/types.h"

namespace fragcheck::scene {

/// The pattern's own levels (docs/scene-format.md "pattern"): level 0 only unless the pattern
/// gives `levels`, each level at the chain's size for that level.
std::vector<PreparedLevel> pattern_levels(const TexturePattern& p, texture::TextureTarget target,
                                          texture::TexelFormat format);

/// Whether a sampler of GLSL type `type` may read `b`'s texture; `why` names the rule broken.
bool texture_fits_sampler(const SamplerBinding& b, const ir::Type& type, std::string* why, std::string* key);

/// Fill `t`'s target, format, levels and state from
/// the scene binding; errors name the scene field.
bool prepare_texture(detail::SceneErrors& err, const SamplerBinding& b, const ir::Type& type,
                     PreparedTexture* t);

}  // namespace fragcheck::scene
