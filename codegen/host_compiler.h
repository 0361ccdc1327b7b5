// Building emitted C++ with the host compiler: fixed flags (strict IEEE, no fast-math), a
// child process under a timeout (killed on expiry: an error, never a hang), an on-disk cache
// of shared objects keyed by a hash of source, flags, runtime headers and compiler version,
// and dlopen/dlsym. Objects stay loaded for the life of the process.
#pragma once

#include <string>
#include <vector>

namespace fragcheck::codegen {

struct HostCompilerOptions {
  std::string compiler;    // empty: $CXX, else the compiler CMake built fragcheck with
  std::string cache_dir;   // empty: $FRAGCHECK_CACHE_DIR, else ${XDG_CACHE_HOME:-~/.cache}/fragcheck
  double timeout_s = 120;  // per compile
  /// Size the cache is kept under: after each new object, the least recently used entries go
  /// until it is back under. 0: $FRAGCHECK_CACHE_MAX_MB megabytes, else 1024 MB; a negative
  /// value (or FRAGCHECK_CACHE_MAX_MB=0) keeps everything.
  int64_t cache_max_bytes = 0;
};

/// A loaded shared object; `handle` is dlopen's.
struct LoadedObject {
  bool ok = false;
  std::string error;       // "internal error: ..." naming the shader, with the compiler's stderr
  void* handle = nullptr;
  std::string path;        // the cached .so
  bool cached = false;     // found in the cache (disk or this process), no compile ran
  double compile_ms = 0;   // host compiler wall time when it ran
  double load_ms = 0;      // dlopen
  /// The cache held this entry truncated or damaged (its bytes no longer match its .sum
  /// check): it was removed and rebuilt, never loaded.
  bool rebuilt_damaged = false;
  void* symbol(const char* name) const;
};

/// The headers emitted kernels include, relative to runtime_include_dir(); installed with the
/// binary (share/fragcheck/include) and part of the cache key.
inline constexpr const char* kRuntimeHeaders[] = {"codegen/runtime/fragcheck_lanes.h", "interp/stage_kernel.h", "ir/ops.def",
                                                  "ir/semantics.h"};
/// Where the emitted kernels' includes are found: $FRAGCHECK_RUNTIME_INCLUDE, else the installed
/// copy (share/fragcheck/include beside the running binary's bin/), else the source tree
/// fragcheck was built from.
std::string runtime_include_dir();

/// The compiler command (first word the program, any further words its leading arguments).
std::vector<std::string> host_compiler_command(const HostCompilerOptions& opts);
/// The fixed flags every kernel is built with.
std::vector<std::string> host_compile_flags();
/// The first line of `<compiler> --version` (part of the cache key); empty if it cannot run.
std::string host_compiler_version(const HostCompilerOptions& opts);
std::string cache_directory(const HostCompilerOptions& opts);
/// Removes least recently used cache entries (<hash>.so with its <hash>.cpp) until the ones
/// left take at most `max_bytes`; `keep` (the entry just built) is never removed. Entries a
/// process has loaded stay valid for it (unlinking does not unmap), and one that another
/// process was about to load is rebuilt by that process. Returns the number removed.
size_t prune_cache(const std::string& dir, int64_t max_bytes, const std::string& keep);

/// Compiles `source` (or finds it in the cache) and loads it. `name` names the shader in
/// error messages.
LoadedObject compile_and_load(const std::string& source, const std::string& name, const HostCompilerOptions& opts = {});

}  // namespace fragcheck::codegen
