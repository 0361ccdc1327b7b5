// Whole-file reads and writes for every command and loader, so that each reports a failure the
// same way.
#pragma once

#include <string>

namespace fragcheck {

/// Reads the whole file as bytes. False (and `out` untouched) when it cannot be opened or read.
bool read_text_file(const std::string& path, std::string* out);

/// Replaces the file, atomically (base/atomic_file.h): the old file stays until the new one is
/// complete. Returns false with `error` ("cannot write 'PATH': reason") when it cannot be
/// written in full.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

}  // namespace fragcheck
