// Rendering requests with OSMesa in the current process: one context for the life of the worker,
// and per request the framebuffers, program, buffers, textures and uniforms, the draws and the
// readback, after which every object the request made is deleted again.
#pragma once

#include <string>

#include "reference/gl_renderer.h"

namespace fragcheck::reference::mesa {

/// Makes the worker's context current; call once, before any render. On success returns an
/// empty string and sets `renderer` to GL_RENDERER; else the reason.
std::string create_context(std::string& renderer);

/// GL_VERSION of the current context ("4.5 (Compatibility Profile) Mesa 22.3.6").
std::string gl_version();

/// Never throws for GL trouble: a failed compile, an incomplete framebuffer or a GL error
/// comes back as !ok with the message. The request must have passed validate_request(). Any
/// number of calls may follow one another: each sets every piece of GL state it depends on and
/// deletes every object it created, so one request cannot see another's textures or state.
GlRenderResult render_with_osmesa(const GlRenderRequest& request);

}  // namespace fragcheck::reference::mesa
