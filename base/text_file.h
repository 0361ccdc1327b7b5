// Whole-file reads and writes for every command and loader, so that each reports a failure the
// same way.
#pragma once

#include <cstddef>
#include <string>

namespace fragcheck {

/// The largest file any command reads whole: shaders, scenes, test files. Bounds the memory a
/// hostile path (a huge file, /dev/zero) can take before anything parses it.
constexpr size_t kMaxInputFileBytes = size_t(64) << 20;

/// Reads the whole file as bytes. False (and `out` untouched) when it cannot be opened or read,
/// or is larger than `max_bytes`; `error` (optional) then says which ("is larger than 64 MiB,
/// the limit for an input file", "Is a directory").
bool read_text_file(const std::string& path, std::string* out, std::string* error = nullptr,
                    size_t max_bytes = kMaxInputFileBytes);

/// Replaces the file, atomically (base/atomic_file.h): the old file stays until the new one is
/// complete. Returns false with `error` ("cannot write 'PATH': reason") when it cannot be
/// written in full.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

}  // namespace fragcheck
