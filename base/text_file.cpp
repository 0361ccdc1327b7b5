#include "base/text_file.h"

#include "base/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace fragcheck {

bool read_text_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return false;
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
