// The GL entry points the worker calls. libOSMesa exports every GL function itself (1292 gl*
// symbols, MESA-NOTES), so GL 2+ functions are linked directly from their prototypes rather
// than looked up through OSMesaGetProcAddress.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>

namespace fragcheck::reference::mesa {

/// "GL_INVALID_OPERATION", or the value in hex for an unknown one.
std::string gl_enum_name(GLenum value);

/// Drains glGetError. Empty when no error is pending, else e.g.
/// "GL_INVALID_VALUE after uploading uniforms".
std::string gl_errors_after(const char* phase);

}  // namespace fragcheck::reference::mesa
