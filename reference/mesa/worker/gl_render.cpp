#include "reference/mesa/worker/gl_render.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "reference/mesa/worker/gl_api.h"
#include "reference/mesa/worker/gl_program.h"

namespace fragcheck::reference::mesa {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// OSMesa needs a window-system buffer to make a context current; every draw goes to the FBOs
// below instead, so it stays tiny and is never read. Static, because the context points at it
// for the rest of the process.
constexpr int kWindowSide = 4;
uint8_t window_buffer[kWindowSide * kWindowSide * 4];

// The context is never destroyed: the worker exits right after writing the result, and
// OSMesaDestroyContext costs softpipe 70-90 ms per render (measured under load: 210 -> 140 ms
// outside the timed phases), which a batch of thousands of shaders would pay in full.
std::string create_context() {
  // No version requested: OSMesa then gives the highest it has (4.5 on llvmpipe, 3.3 on
  // softpipe, MESA-NOTES C.1), and both accept GLSL ES 1.00, 3.00 and 3.10.
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    const char* driver = std::getenv("GALLIUM_DRIVER");
    return std::string("OSMesaCreateContextAttribs failed (GALLIUM_DRIVER=") +
           (driver ? driver : "unset") + ")";
  }
  if (!OSMesaMakeCurrent(context, window_buffer, GL_UNSIGNED_BYTE, kWindowSide, kWindowSide)) {
    return "OSMesaMakeCurrent failed";
  }
  return {};
}

GLint get_int(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

std::string make_framebuffer(GLenum color_format, const char* what, int width, int height,
                             GLuint& framebuffer) {
  GLuint renderbuffers[2];
  glGenRenderbuffers(2, renderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, color_format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
  // Depth with stencil: the stencil records which pixels a fragment reached (coverage).
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            renderbuffers[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers[1]);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return std::string(what) + " framebuffer incomplete: " + gl_enum_name(status);
  }
  return gl_errors_after(what);
}

std::string upload_attributes(GLuint program, const GlRenderRequest& request) {
  for (const GlAttribute& attribute : request.attributes) {
    const GLint location = glGetAttribLocation(program, attribute.name.c_str());
    if (location < 0) continue;  // not used by the shader, or no such attribute
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attribute.data.size() * sizeof(float)),
                 attribute.data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(static_cast<GLuint>(location), attribute.components, GL_FLOAT, GL_FALSE,
                          0, nullptr);
    glEnableVertexAttribArray(static_cast<GLuint>(location));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (!request.indices.empty()) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);  // stays bound for glDrawElements
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(request.indices.size() * sizeof(uint32_t)),
                 request.indices.data(), GL_STATIC_DRAW);
  }
  return gl_errors_after("uploading vertex data");
}

std::string upload_textures(const GlRenderRequest& request) {
  const GLint max_units = get_int(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  const GLint max_size = get_int(GL_MAX_TEXTURE_SIZE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const GlTexture& texture : request.textures) {
    const std::string what = "texture on unit " + std::to_string(texture.unit);
    if (texture.unit >= max_units) {
      return what + ": this driver has " + std::to_string(max_units) + " units";
    }
    GLuint name = 0;
    glGenTextures(1, &name);
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(texture.unit));
    glBindTexture(GL_TEXTURE_2D, name);
    // The levels go in as given and nothing else is set (no GL_TEXTURE_MAX_LEVEL): which level
    // counts make a texture complete, and what an incomplete one samples, comes in a later issue.
    for (size_t level = 0; level < texture.levels.size(); ++level) {
      const GlTexture::Level& l = texture.levels[level];
      if (l.width > max_size || l.height > max_size) {
        return what + ": level " + std::to_string(level) + " exceeds GL_MAX_TEXTURE_SIZE " +
               std::to_string(max_size);
      }
      glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA8, l.width, l.height, 0,
                   GL_RGBA, GL_UNSIGNED_BYTE, l.data.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(texture.min_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(texture.mag_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(texture.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(texture.wrap_t));
    if (std::string error = gl_errors_after(what.c_str()); !error.empty()) return error;
  }
  glActiveTexture(GL_TEXTURE0);
  return {};
}

void apply_state(const GlRenderRequest& request) {
  glViewport(0, 0, request.width, request.height);
  glClearColor(request.clear_color[0], request.clear_color[1], request.clear_color[2],
               request.clear_color[3]);
  glClearDepth(1.0);
  if (request.depth_test) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  if (request.cull == GlRenderRequest::Cull::kNone) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(request.cull == GlRenderRequest::Cull::kBack ? GL_BACK : GL_FRONT);
  }
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  // On by default and measured to have no effect (MESA-NOTES C.5); off so that stays true.
  glDisable(GL_DITHER);
  // Without this glReadPixels(GL_FLOAT) clamps to [0,1] (MESA-NOTES C.4) and the float target
  // would lose exactly the values it exists to keep.
  glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

void clear_and_draw(const GlRenderRequest& request) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (request.indices.empty()) {
    glDrawArrays(request.topology, 0, static_cast<GLsizei>(request.vertex_count));
  } else {
    glDrawElements(request.topology, static_cast<GLsizei>(request.indices.size()), GL_UNSIGNED_INT,
                   nullptr);
  }
}

}  // namespace

GlRenderResult render_with_osmesa(const GlRenderRequest& request) {
  GlRenderResult result;
  result.width = request.width;
  result.height = request.height;
  auto fail = [&result](std::string message) {
    result.ok = false;
    result.error = std::move(message);
    return std::move(result);
  };

  // Setup: context, then one framebuffer per readback format.
  auto phase = Clock::now();
  if (std::string error = create_context(); !error.empty()) return fail(error);
  if (const GLubyte* renderer = glGetString(GL_RENDERER)) {
    result.renderer = reinterpret_cast<const char*>(renderer);
  }
  GLint viewport_max[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport_max);
  const GLint max_side =
      std::min({get_int(GL_MAX_RENDERBUFFER_SIZE), viewport_max[0], viewport_max[1]});
  if (request.width > max_side || request.height > max_side) {
    return fail("image size " + std::to_string(request.width) + "x" +
                std::to_string(request.height) + " exceeds this driver's limit of " +
                std::to_string(max_side));
  }
  GLuint rgba8_target = 0, float_target = 0;
  if (std::string error =
          make_framebuffer(GL_RGBA8, "RGBA8", request.width, request.height, rgba8_target);
      !error.empty()) {
    return fail(error);
  }
  if (std::string error =
          make_framebuffer(GL_RGBA32F, "RGBA32F", request.width, request.height, float_target);
      !error.empty()) {
    return fail(error);
  }
  result.setup_ms = ms_since(phase);

  phase = Clock::now();
  GLuint program = 0;
  if (std::string error = build_program(request, program); !error.empty()) return fail(error);
  if (std::string error = gl_errors_after("compiling and linking"); !error.empty()) {
    return fail(error);
  }
  result.compile_ms = ms_since(phase);

  phase = Clock::now();
  glUseProgram(program);
  if (std::string error = upload_attributes(program, request); !error.empty()) return fail(error);
  if (std::string error = upload_textures(request); !error.empty()) return fail(error);
  if (std::string error = set_uniforms(program, request.uniforms); !error.empty()) {
    return fail(error);
  }
  if (std::string error = gl_errors_after("setting uniforms"); !error.empty()) return fail(error);
  result.upload_ms = ms_since(phase);

  apply_state(request);
  if (std::string error = gl_errors_after("setting render state"); !error.empty()) {
    return fail(error);
  }

  glBindFramebuffer(GL_FRAMEBUFFER, rgba8_target);
  // llvmpipe JIT-compiles its shader variants (keyed, among others, by the colour format) at
  // the first draw, 20-130 ms (MESA-NOTES C.10). One untimed draw keeps that out of render_ms,
  // which is meant to be the cost of a draw; it still counts in the caller's total_ms.
  clear_and_draw(request);
  glFinish();
  phase = Clock::now();
  for (int i = 0; i < request.repeat; ++i) clear_and_draw(request);
  glFinish();
  result.render_ms = ms_since(phase) / request.repeat;
  glBindFramebuffer(GL_FRAMEBUFFER, float_target);
  // Coverage: every fragment that survives discard and the depth test writes stencil 1, so the
  // comparison can tell a pixel no primitive reached (an edge pixel) from a colour difference.
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  clear_and_draw(request);
  glFinish();
  glDisable(GL_STENCIL_TEST);
  if (std::string error = gl_errors_after("drawing"); !error.empty()) return fail(error);

  phase = Clock::now();
  const size_t values = size_t(request.width) * size_t(request.height) * 4;
  result.rgba8.resize(values);
  result.rgba_float.resize(values);
  glBindFramebuffer(GL_FRAMEBUFFER, rgba8_target);
  glReadPixels(0, 0, request.width, request.height, GL_RGBA, GL_UNSIGNED_BYTE, result.rgba8.data());
  glBindFramebuffer(GL_FRAMEBUFFER, float_target);
  glReadPixels(0, 0, request.width, request.height, GL_RGBA, GL_FLOAT, result.rgba_float.data());
  result.covered.resize(values / 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, request.width, request.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, result.covered.data());
  result.readback_ms = ms_since(phase);
  if (std::string error = gl_errors_after("reading pixels"); !error.empty()) {
    result.rgba8.clear();
    result.rgba_float.clear();
    result.covered.clear();
    return fail(error);
  }
  result.ok = true;
  return result;
}

}  // namespace fragcheck::reference::mesa
