// Host compiler driver: posix_spawn in its own process group (so a timeout kills cc1plus and
// as too), stderr to a file, atomic rename into the cache, dlopen.
#include "codegen/host_compiler.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "base/stopwatch.h"
#include "interp/stage_kernel.h"

extern char** environ;

#ifndef FRAGCHECK_HOST_CXX
#define FRAGCHECK_HOST_CXX "c++"
#endif
#ifndef FRAGCHECK_CODEGEN_INCLUDE
#define FRAGCHECK_CODEGEN_INCLUDE "."
#endif

namespace fragcheck::codegen {

namespace {

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

struct ChildResult {
  bool started = false, timed_out = false;
  int status = -1;
  std::string error;
};

/// Runs argv with stdout and stderr to `output`, killing its process group after `timeout_s`.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& output, double timeout_s) {
  ChildResult r;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, args[0], &fa, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    r.error = "cannot run '" + argv[0] + "': " + std::strerror(rc);
    return r;
  }
  r.started = true;
  Stopwatch t0;
  for (;;) {
    int status = 0;
    pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) {
      r.status = status;
      return r;
    }
    if (w < 0 && errno != EINTR) {
      r.error = std::string("waitpid: ") + std::strerror(errno);
      return r;
    }
    if (t0.ms() > timeout_s * 1000.0) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

/// The compiler program's path on $PATH (or as given) and its size and mtime, which stand in
/// for its version across processes: running `--version` costs ~10 ms per process.
std::string program_identity(const std::string& program) {
  std::string path = program;
  if (program.find('/') == std::string::npos) {
    const char* env = std::getenv("PATH");
    std::istringstream dirs(env ? env : "");
    for (std::string d; std::getline(dirs, d, ':');)
      if (!d.empty() && access((d + "/" + program).c_str(), X_OK) == 0) {
        path = d + "/" + program;
        break;
      }
  }
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return "";
  return path + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

std::string tail(const std::string& s, size_t max) { return s.size() <= max ? s : "..." + s.substr(s.size() - max); }

std::mutex g_mutex;
std::map<std::string, void*> g_loaded;  // cache path -> dlopen handle, this process

/// A cache object's check, kept beside it in "<entry>.so.sum": its size and FNV-1a digest.
/// dlopen would map a truncated or corrupted object and run whatever its bytes are, so an
/// entry is loaded only when its bytes still have the digest written when it was built
/// (FNV-1a finds accidental damage, not a forgery: the cache is the user's own folder).
std::string object_digest(const std::string& path) {
  std::string bytes = read_file(path);
  if (bytes.empty()) return "";
  char digest[48];
  std::snprintf(digest, sizeof digest, "%zu %016llx\n", bytes.size(), static_cast<unsigned long long>(fnv1a(bytes)));
  return digest;
}
std::map<std::string, std::string> g_versions;
std::atomic<uint64_t> g_counter{0};

}  // namespace

void* LoadedObject::symbol(const char* name) const { return handle ? dlsym(handle, name) : nullptr; }

std::vector<std::string> host_compiler_command(const HostCompilerOptions& opts) {
  std::string c = opts.compiler;
  if (c.empty()) {
    const char* env = std::getenv("CXX");
    c = env && *env ? env : FRAGCHECK_HOST_CXX;
  }
  std::vector<std::string> words = split_words(c);
  if (words.empty()) words.push_back("c++");
  return words;
}

std::string runtime_include_dir() {
  static const std::string dir = [] {
    if (const char* env = std::getenv("FRAGCHECK_RUNTIME_INCLUDE"); env && *env) return std::string(env);
    // An installed fragcheck (bin/fragcheck) finds them in share/fragcheck/include beside bin/.
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const std::filesystem::path installed = self.parent_path().parent_path() / "share" / "fragcheck" / "include";
      if (std::filesystem::exists(installed / kRuntimeHeaders[0], ec)) return installed.string();
    }
    return std::string(FRAGCHECK_CODEGEN_INCLUDE);
  }();
  return dir;
}

std::vector<std::string> host_compile_flags() {
  // -ffp-contract=off and no fast-math: each float op is the one IEEE operation the
  // interpreter performs. -fno-math-errno only lets sqrt inline and vectorize; no value changes.
  return {"-std=c++20", "-O2", "-fPIC", "-shared", "-ffp-contract=off", "-fno-fast-math", "-fno-math-errno",
          "-fno-strict-aliasing", "-w", "-I" + runtime_include_dir()};
}

std::string host_compiler_version(const HostCompilerOptions& opts) {
  std::vector<std::string> cmd = host_compiler_command(opts);
  std::string key;
  for (const std::string& w : cmd) key += w + " ";
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_versions.find(key);
    if (it != g_versions.end()) return it->second;
  }
  std::string out = (std::filesystem::temp_directory_path() /
                     ("fragcheck-cxx-version-" + std::to_string(getpid()) + "-" + std::to_string(g_counter++)))
                        .string();
  cmd.push_back("--version");
  ChildResult r = run_child(cmd, out, 30);
  std::string text = r.started && !r.timed_out && WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0 ? read_file(out) : "";
  std::remove(out.c_str());
  std::string line = text.substr(0, text.find('\n'));
  std::lock_guard<std::mutex> lock(g_mutex);
  g_versions[key] = line;
  return line;
}

std::string cache_directory(const HostCompilerOptions& opts) {
  if (!opts.cache_dir.empty()) return opts.cache_dir;
  if (const char* d = std::getenv("FRAGCHECK_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/fragcheck";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/.cache/fragcheck";
}

namespace {

int64_t cache_limit(const HostCompilerOptions& opts) {
  if (opts.cache_max_bytes != 0) return opts.cache_max_bytes;
  if (const char* mb = std::getenv("FRAGCHECK_CACHE_MAX_MB"); mb && *mb) {
    char* end = nullptr;
    long long v = std::strtoll(mb, &end, 10);
    if (end && *end == 0 && v >= 0) return v == 0 ? -1 : int64_t(v) * 1024 * 1024;
  }
  return int64_t(1024) * 1024 * 1024;
}

/// A cache entry's name: 16 hex digits and ".so" (what compile_and_load writes; anything else
/// in the folder, a user's file or another process's temporary, is left alone).
bool is_entry_name(const std::string& f) {
  if (f.size() != 19 || f.compare(16, 3, ".so") != 0) return false;
  return std::all_of(f.begin(), f.begin() + 16, [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

}  // namespace

size_t prune_cache(const std::string& dir, int64_t max_bytes, const std::string& keep) {
  namespace fs = std::filesystem;
  if (max_bytes < 0) return 0;
  struct Entry {
    fs::path so, cpp;
    fs::file_time_type used;
    int64_t bytes;
  };
  std::vector<Entry> entries;
  int64_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (!is_entry_name(p.filename().string())) continue;
    Entry e{p, fs::path(p).replace_extension(".cpp"), fs::last_write_time(p, ec), 0};
    if (ec) continue;
    std::error_code size_ec;
    e.bytes = int64_t(fs::file_size(e.so, size_ec));
    if (size_ec) continue;
    uintmax_t cpp = fs::file_size(e.cpp, size_ec);
    if (!size_ec) e.bytes += int64_t(cpp);
    total += e.bytes;
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  size_t removed = 0;
  const fs::path kept(keep);
  for (const Entry& e : entries) {
    if (total <= max_bytes) break;
    if (e.so == kept) continue;
    std::error_code rm;
    fs::remove(e.so, rm);
    fs::remove(e.cpp, rm);
    fs::remove(fs::path(e.so).concat(".sum"), rm);
    total -= e.bytes;
    ++removed;
  }
  return removed;
}

LoadedObject compile_and_load(const std::string& source, const std::string& name, const HostCompilerOptions& opts) {
  LoadedObject out;
  auto fail = [&](const std::string& what) {
    out.ok = false;
    out.error = "internal error: compiling '" + name + "' to C++: " + what;
    return out;
  };
  std::string dir = cache_directory(opts);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail("cannot create the cache directory " + dir + ": " + ec.message());
  // The version line is remembered in the cache under the program's identity.
  std::string version;
  std::string identity = program_identity(host_compiler_command(opts)[0]);
  char idhex[17];
  std::snprintf(idhex, sizeof idhex, "%016llx", static_cast<unsigned long long>(fnv1a(identity)));
  std::string version_file = dir + "/compiler-" + idhex + ".version";
  if (!identity.empty()) version = read_file(version_file);
  if (version.empty()) {
    version = host_compiler_version(opts);
    if (!version.empty() && !identity.empty()) {
      std::string tmp = version_file + "." + std::to_string(getpid()) + "." + std::to_string(g_counter++);
      std::ofstream(tmp, std::ios::binary) << version;
      std::rename(tmp.c_str(), version_file.c_str());
    }
  }
  if (version.empty()) return fail("the host compiler '" + host_compiler_command(opts)[0] + "' does not run");
  // The key covers everything that decides the object's bits: the source, the headers it
  // includes, the command and flags, the compiler's version.
  std::string key_text = source;
  for (const char* h : kRuntimeHeaders) key_text += read_file(runtime_include_dir() + "/" + h);
  for (const std::string& w : host_compiler_command(opts)) key_text += "\n" + w;
  for (const std::string& f : host_compile_flags()) key_text += "\n" + f;
  key_text += "\n" + version;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key_text)));
  out.path = dir + "/" + hex + ".so";
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    auto it = g_loaded.find(out.path);
    if (it != g_loaded.end()) {
      out.ok = true;
      out.cached = true;
      out.handle = it->second;
      return out;
    }
  }
  auto load = [&]() -> bool {
    Stopwatch t;
    out.handle = dlopen(out.path.c_str(), RTLD_NOW | RTLD_LOCAL);
    out.load_ms = t.ms();
    return out.handle != nullptr;
  };
  struct stat st {};
  const std::string sum_path = out.path + ".sum";
  const bool present = stat(out.path.c_str(), &st) == 0;
  const bool intact = present && !read_file(sum_path).empty() && object_digest(out.path) == read_file(sum_path);
  if (present && !intact) {
    // Truncated, damaged, or written without its check: rebuilt below, never loaded.
    std::remove(out.path.c_str());
    std::remove(sum_path.c_str());
    out.rebuilt_damaged = true;
  }
  if (intact && load()) {
    out.cached = true;
    // A hit counts as a use: pruning removes the least recently used entries first.
    std::error_code ec;
    std::filesystem::last_write_time(out.path, std::filesystem::file_time_type::clock::now(), ec);
  } else {
    // Write the source and build next to the cache entry under unique names, then rename:
    // concurrent fragcheck processes never see a half-written object.
    std::string unique = out.path + "." + std::to_string(getpid()) + "." + std::to_string(g_counter++);
    std::string src = unique + ".cpp", obj = unique + ".tmp.so", log = unique + ".log";
    {
      std::ofstream f(src, std::ios::binary);
      f << source;
      if (!f) return fail("cannot write " + src);
    }
    std::vector<std::string> cmd = host_compiler_command(opts);
    for (const std::string& f : host_compile_flags()) cmd.push_back(f);
    cmd.insert(cmd.end(), {"-x", "c++", src, "-o", obj});
    Stopwatch t;
    ChildResult r = run_child(cmd, log, opts.timeout_s);
    out.compile_ms = t.ms();
    std::string messages = read_file(log);
    std::remove(log.c_str());
    if (!r.started) {
      std::remove(src.c_str());
      return fail(r.error);
    }
    if (r.timed_out) {
      std::remove(src.c_str());
      std::remove(obj.c_str());
      return fail("the host compiler did not finish within " + std::to_string(int(opts.timeout_s)) + " s (killed)");
    }
    if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
      std::remove(obj.c_str());
      // The source stays for inspection.
      return fail("the host compiler failed (source kept in " + src + "):\n" + tail(messages, 4000));
    }
    // The source stays next to its object (<hash>.cpp) for reading what ran.
    std::rename(src.c_str(), (out.path.substr(0, out.path.size() - 3) + ".cpp").c_str());
    // The check goes into place before the object, so a reader that finds the object finds it.
    {
      const std::string sum_tmp = unique + ".sum";
      std::ofstream f(sum_tmp, std::ios::binary);
      f << object_digest(obj);
      f.close();
      if (!f || std::rename(sum_tmp.c_str(), sum_path.c_str()) != 0) {
        std::remove(sum_tmp.c_str());
        std::remove(obj.c_str());
        return fail("cannot write the cache entry's check " + sum_path);
      }
    }
    if (std::rename(obj.c_str(), out.path.c_str()) != 0) {
      std::remove(obj.c_str());
      return fail("cannot move the object into the cache: " + std::string(std::strerror(errno)));
    }
    if (!load()) return fail(std::string("dlopen: ") + dlerror());
    prune_cache(dir, cache_limit(opts), out.path);
  }
  const auto* abi = static_cast<const int32_t*>(dlsym(out.handle, "fragcheck_kernel_abi"));
  if (!abi) return fail("the object exports no fragcheck_kernel_abi");
  if (*abi != interp::kStageKernelAbi)
    return fail("the object was built for kernel ABI " + std::to_string(*abi) + ", not " +
                std::to_string(interp::kStageKernelAbi));
  std::lock_guard<std::mutex> lock(g_mutex);
  g_loaded[out.path] = out.handle;
  out.ok = true;
  return out;
}

}  // namespace fragcheck::codegen
