#include "base/text_file.h"

#include "base/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace fragcheck {

bool read_text_file(const std::string& path, std::string* out, std::string* error, size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = std::strerror(errno);
    return false;
  }
  // In chunks, so that a file that never ends (a device, a pipe) stops at the limit.
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, size_t(in.gcount()));
    if (text.size() > max_bytes) {
      if (error) *error = "is larger than " + std::to_string(max_bytes >> 20) + " MiB, the limit for an input file";
      return false;
    }
    if (in.eof()) break;
  }
  if (in.bad()) {
    if (error) *error = errno ? std::strerror(errno) : "read error";
    return false;
  }
  *out = std::move(text);
  return true;
}

bool write_text_file(const std::string& path, const std::string& text, std::string* error) {
  AtomicFile file(path);  // in full or not at all (a full disk, an interrupted run)
  std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
  if (!out) {
    if (error) *error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  out.write(text.data(), std::streamsize(text.size()));
  out.close();
  if (!out) {
    if (error) *error = "cannot write '" + path + "': the write did not complete";
    return false;
  }
  return file.commit(error);
}

}  // namespace fragcheck
