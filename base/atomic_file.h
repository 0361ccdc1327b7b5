// A file that appears in full or not at all. Every output a command writes (images, reports,
// JUnit XML, emitted headers) goes through one, so an interrupted run (SIGINT, SIGTERM) or a
// full disk never leaves a truncated file where a good one was expected.
#pragma once

#include <string>

namespace fragcheck {

/// The data goes to a temporary file beside `path` (same directory, so the rename stays on
/// one file system, and same extension, so writers that choose the format by it still do);
/// commit() renames it over `path`. Destroyed without commit(), it removes the temporary. A
/// process killed by SIGINT or SIGTERM removes its live temporaries before it dies.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write.
  const std::string& temp_path() const { return temp_; }
  /// Moves the temporary into place. False with `error` ("cannot write 'PATH': reason").
  bool commit(std::string* error);

 private:
  std::string path_, temp_;
  int slot_ = -1;  // in the signal handler's list
  bool committed_ = false;
};

}  // namespace fragcheck
