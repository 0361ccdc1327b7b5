// One render of a request with OSMesa, in the current process: context, framebuffers, program,
// buffers, textures, uniforms, draws, readback.
#pragma once

#include "reference/gl_renderer.h"

namespace fragcheck::reference::mesa {

/// Never throws for GL trouble: a failed compile, an incomplete framebuffer or a GL error
/// comes back as !ok with the message. The request must have passed validate_request().
/// Call once per process: the context stays current until the process exits.
GlRenderResult render_with_osmesa(const GlRenderRequest& request);

}  // namespace fragcheck::reference::mesa
