#include "reference/mesa/worker/gl_render.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "reference/mesa/protocol.h"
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

GLint get_int(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

// Every object one request creates, deleted when the request is done, whichever way it ends.
// Deleting a bound object unbinds it (GL 4.5 §5.1.2), so afterwards the context is back to
// its objects-free state: default framebuffer, vertex array and texture objects bound.
class RequestObjects {
 public:
  RequestObjects() = default;
  RequestObjects(const RequestObjects&) = delete;
  RequestObjects& operator=(const RequestObjects&) = delete;
  ~RequestObjects() {
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    glActiveTexture(GL_TEXTURE0);
    if (program) glDeleteProgram(program);
    delete_all(textures, glDeleteTextures);
    delete_all(buffers, glDeleteBuffers);
    delete_all(framebuffers, glDeleteFramebuffers);
    delete_all(renderbuffers, glDeleteRenderbuffers);
    delete_all(vertex_arrays, glDeleteVertexArrays);
    // A failed request may leave errors queued; the next one must start with none.
    while (glGetError() != GL_NO_ERROR) {
    }
  }

  GLuint add(std::vector<GLuint>& list, void (*gen)(GLsizei, GLuint*)) {
    GLuint name = 0;
    gen(1, &name);
    list.push_back(name);
    return name;
  }

  GLuint program = 0;
  std::vector<GLuint> textures, buffers, framebuffers, renderbuffers, vertex_arrays;

 private:
  static void delete_all(const std::vector<GLuint>& names, void (*del)(GLsizei, const GLuint*)) {
    if (!names.empty()) del(static_cast<GLsizei>(names.size()), names.data());
  }
};

std::string make_framebuffer(RequestObjects& objects, GLenum color_format, const char* what,
                             int width, int height, GLuint& framebuffer) {
  const GLuint renderbuffers[2] = {objects.add(objects.renderbuffers, glGenRenderbuffers),
                                   objects.add(objects.renderbuffers, glGenRenderbuffers)};
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, color_format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
  // Depth with stencil: the stencil records which pixels a fragment reached (coverage).
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  framebuffer = objects.add(objects.framebuffers, glGenFramebuffers);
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

std::string upload_attributes(RequestObjects& objects, GLuint program,
                              const GlRenderRequest& request) {
  // A vertex array object of its own: the enabled arrays are its state, and deleting it at
  // the end leaves the next request with none enabled.
  glBindVertexArray(objects.add(objects.vertex_arrays, glGenVertexArrays));
  for (const GlAttribute& attribute : request.attributes) {
    const GLint location = glGetAttribLocation(program, attribute.name.c_str());
    if (location < 0) continue;  // not used by the shader, or no such attribute
    glBindBuffer(GL_ARRAY_BUFFER, objects.add(objects.buffers, glGenBuffers));
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(attribute.data.size() * sizeof(float)),
                 attribute.data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(static_cast<GLuint>(location), attribute.components, GL_FLOAT, GL_FALSE,
                          0, nullptr);
    glEnableVertexAttribArray(static_cast<GLuint>(location));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (!request.indices.empty()) {
    // Stays bound (vertex array state) for glDrawElements.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, objects.add(objects.buffers, glGenBuffers));
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(request.indices.size() * sizeof(uint32_t)),
                 request.indices.data(), GL_STATIC_DRAW);
  }
  return gl_errors_after("uploading vertex data");
}

std::string enum_text(uint32_t value) {
  const char* name = texture_enum_name(value);
  return name ? name : gl_enum_name(value);
}

bool is_nearest_only(const GlTexture& t) {
  return t.mag_filter == GL_NEAREST &&
         (t.min_filter == GL_NEAREST || t.min_filter == GL_NEAREST_MIPMAP_NEAREST);
}

// ES 3.0.6 §3.8.13 makes a texture incomplete when a non-nearest filter meets a format that is
// not texture-filterable (table 3.13: RGBA32F), or a depth format without comparison. Desktop
// GL 4.5 filters both, so the worker reproduces the ES rule itself: the unit keeps the default
// texture object, which has no image, and GL samples an incomplete texture as (0, 0, 0, 1)
// exactly as ES does. Integer formats need nothing: desktop GL has the same rule for them.
bool es3_unfilterable(const GlTexture& t) {
  if (is_nearest_only(t)) return false;
  if (t.internal_format == GL_RGBA32F) return true;
  return t.format == GL_DEPTH_COMPONENT && t.compare_mode == GL_NONE;
}

// The driver's size limits for one target (GL 4.5 table 23.53): `depth` is the 3D depth, the
// array layers or the 6 faces of a cube map.
struct TargetLimits {
  GLint side = 0, depth = 1;
};

TargetLimits limits_for(GLenum target) {
  switch (target) {
    case GL_TEXTURE_3D: {
      const GLint n = get_int(GL_MAX_3D_TEXTURE_SIZE);
      return {n, n};
    }
    case GL_TEXTURE_CUBE_MAP: return {get_int(GL_MAX_CUBE_MAP_TEXTURE_SIZE), 6};
    case GL_TEXTURE_2D_ARRAY:
      return {get_int(GL_MAX_TEXTURE_SIZE), get_int(GL_MAX_ARRAY_TEXTURE_LAYERS)};
    default: return {get_int(GL_MAX_TEXTURE_SIZE), 1};
  }
}

std::string upload_texture(RequestObjects& objects, const GlTexture& texture,
                           const std::string& what) {
  const GLenum target = texture.target;
  if (es3_unfilterable(texture)) {
    glBindTexture(target, 0);
    return {};
  }
  const TargetLimits limits = limits_for(target);
  const size_t texel = static_cast<size_t>(texel_bytes(texture.format, texture.type));
  glBindTexture(target, objects.add(objects.textures, glGenTextures));
  for (size_t level = 0; level < texture.levels.size(); ++level) {
    const GlTexture::Level& l = texture.levels[level];
    if (l.width > limits.side || l.height > limits.side || l.depth > limits.depth) {
      return what + ": level " + std::to_string(level) + " is " + std::to_string(l.width) + "x" +
             std::to_string(l.height) + "x" + std::to_string(l.depth) +
             ", beyond this driver's limit of " + std::to_string(limits.side) + " per side and " +
             std::to_string(limits.depth) + " deep";
    }
    const auto lod = static_cast<GLint>(level);
    const auto internal = static_cast<GLint>(texture.internal_format);
    switch (target) {
      case GL_TEXTURE_CUBE_MAP: {
        // Faces one after the other in GL's order, +X, -X, +Y, -Y, +Z, -Z (the enum order).
        const size_t face_bytes = size_t(l.width) * size_t(l.height) * texel;
        for (GLenum face = 0; face < 6; ++face) {
          glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, lod, internal, l.width, l.height, 0,
                       texture.format, texture.type, l.data.data() + face * face_bytes);
        }
        break;
      }
      case GL_TEXTURE_3D:
      case GL_TEXTURE_2D_ARRAY:
        glTexImage3D(target, lod, internal, l.width, l.height, l.depth, 0, texture.format,
                     texture.type, l.data.data());
        break;
      default:
        glTexImage2D(target, lod, internal, l.width, l.height, 0, texture.format, texture.type,
                     l.data.data());
        break;
    }
  }
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(texture.min_filter));
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(texture.mag_filter));
  glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(texture.wrap_s));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(texture.wrap_t));
  glTexParameteri(target, GL_TEXTURE_WRAP_R, static_cast<GLint>(texture.wrap_r));
  // The LOD state only when it differs from GL's defaults (ES 3.0 §3.8.7, table 6.10), so a
  // request that does not use it leaves the texture exactly as ES 2.0 would have it.
  const GlTexture defaults;
  if (texture.min_lod != defaults.min_lod) glTexParameterf(target, GL_TEXTURE_MIN_LOD, texture.min_lod);
  if (texture.max_lod != defaults.max_lod) glTexParameterf(target, GL_TEXTURE_MAX_LOD, texture.max_lod);
  if (texture.base_level != defaults.base_level) {
    glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, texture.base_level);
  }
  if (texture.max_level != defaults.max_level) {
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, texture.max_level);
  }
  if (texture.format == GL_DEPTH_COMPONENT) {
    // A compatibility context keeps GL 2's DEPTH_TEXTURE_MODE, LUMINANCE by default, which
    // samples a depth texture as (D, D, D, 1); ES 3.0 §3.8.15 (and core GL) give (D, 0, 0, 1).
    glTexParameteri(target, GL_DEPTH_TEXTURE_MODE, GL_RED);
    glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, static_cast<GLint>(texture.compare_mode));
    glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(texture.compare_func));
  }
  return gl_errors_after(what.c_str());
}

std::string upload_textures(RequestObjects& objects, const GlRenderRequest& request) {
  const GLint max_units = get_int(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const GlTexture& texture : request.textures) {
    const std::string what = "texture on unit " + std::to_string(texture.unit) + " (" +
                             enum_text(texture.target) + ", " +
                             enum_text(texture.internal_format) + " from " +
                             enum_text(texture.format) + " / " + enum_text(texture.type) + ")";
    if (texture.unit >= max_units) {
      return what + ": this driver has " + std::to_string(max_units) + " units";
    }
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(texture.unit));
    if (std::string error = upload_texture(objects, texture, what); !error.empty()) return error;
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
  glDisable(GL_STENCIL_TEST);
  if (request.seamless_cube) {
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  } else {
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  }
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

// The context lives as long as the worker: OSMesaDestroyContext costs softpipe 70-90 ms
// (measured under load), and a context per request would pay that and the creation again each
// time; the requests clean up after themselves instead (RequestObjects, apply_state).
std::string create_context(std::string& renderer) {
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
  if (const GLubyte* name = glGetString(GL_RENDERER)) {
    renderer = reinterpret_cast<const char*>(name);
  }
  return {};
}

std::string gl_version() {
  const GLubyte* v = glGetString(GL_VERSION);
  return v ? reinterpret_cast<const char*>(v) : "";
}

GlRenderResult render_with_osmesa(const GlRenderRequest& request) {
  GlRenderResult result;
  result.width = request.width;
  result.height = request.height;
  auto fail = [&result](std::string message) {
    result.ok = false;
    result.error = std::move(message);
    return std::move(result);
  };

  // Cleans up when this returns: its destructor runs after the returned result is made.
  RequestObjects objects;
  // Setup: one framebuffer per readback format (the context exists already).
  auto phase = Clock::now();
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
          make_framebuffer(objects, GL_RGBA8, "RGBA8", request.width, request.height, rgba8_target);
      !error.empty()) {
    return fail(error);
  }
  if (std::string error =
          make_framebuffer(objects, GL_RGBA32F, "RGBA32F", request.width, request.height,
                           float_target);
      !error.empty()) {
    return fail(error);
  }
  result.setup_ms = ms_since(phase);

  phase = Clock::now();
  GLuint& program = objects.program;
  if (std::string error = build_program(request, program); !error.empty()) return fail(error);
  if (std::string error = gl_errors_after("compiling and linking"); !error.empty()) {
    return fail(error);
  }
  result.compile_ms = ms_since(phase);

  phase = Clock::now();
  glUseProgram(program);
  if (std::string error = upload_attributes(objects, program, request); !error.empty()) {
    return fail(error);
  }
  if (std::string error = upload_textures(objects, request); !error.empty()) return fail(error);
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
