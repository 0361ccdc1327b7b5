// What every fuzz target shares: the entry point libFuzzer calls (and the replay driver,
// replay_main.cpp, which runs committed inputs in the normal test suite), and a scratch file
// for targets whose code under test reads a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fragcheck::fuzz {

/// A per-process directory for scratch files, created on first use (removed at exit).
const std::string& scratch_dir();
/// Writes `size` bytes to scratch_dir()/name and returns the path.
std::string write_scratch(const std::string& name, const uint8_t* data, size_t size);

}  // namespace fragcheck::fuzz
