#include "cli/version.h"

#include "codegen/host_compiler.h"
#include "frontend/frontend.h"
#include "reference/mesa/osmesa_renderer.h"

#ifndef FRAGCHECK_VERSION
#define FRAGCHECK_VERSION "unknown"
#endif

namespace fragcheck::cli {

namespace {

/// "22.3.6" out of GL_VERSION "4.5 (Compatibility Profile) Mesa 22.3.6", or all of it.
std::string mesa_release(const std::string& gl_version) {
  const size_t at = gl_version.find("Mesa ");
  if (at == std::string::npos) return gl_version;
  const std::string rest = gl_version.substr(at + 5);
  return rest.substr(0, rest.find(' '));
}

}  // namespace

std::string version_text() {
  std::string s = "fragcheck " FRAGCHECK_VERSION "\n";
  s += "glslang " + frontend::glslang_version() + "\n";
  reference::OsmesaOptions options;
  options.timeout_seconds = 20;
  reference::MesaIdentity mesa;
  std::string error;
  if (reference::identify_mesa(options, &mesa, &error))
    s += "Mesa " + mesa_release(mesa.gl_version) + " (" + mesa.gl_renderer + "; GL " + mesa.gl_version +
         "), worker " + mesa.worker + "\n";
  else
    s += "Mesa: unavailable: " + error + "\n";
  codegen::HostCompilerOptions host;
  std::string compiler = codegen::host_compiler_command(host).front();
  std::string compiler_version = codegen::host_compiler_version(host);
  s += "cpp engine: host compiler " + compiler + " (" +
       (compiler_version.empty() ? std::string("does not run") : compiler_version) + "), runtime headers " +
       codegen::runtime_include_dir();
  return s;
}

}  // namespace fragcheck::cli
