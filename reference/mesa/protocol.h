// The byte format between the parent (osmesa_renderer.cpp) and fragcheck-mesa-worker. Both
// sides are built from this one file, so the format only has to survive a pipe, not a release:
// a version bump is a recompile. Decoding still trusts nothing, because the bytes come from a
// process that may have crashed halfway or been fed a hostile shader.
//
// Layout: u32 magic, u32 version, u64 payload size, payload. All integers little-endian, floats
// as their IEEE bits; strings and arrays are a u32 element count followed by the elements.
//
// Conversation: the worker starts with a greeting, a result frame without an image whose
// `renderer` is GL_RENDERER (or, when no context could be made, ok=false and the reason). Then
// it answers each request frame on stdin with one result frame on stdout, in order, until stdin
// ends. The header's payload size delimits frames, so one pipe carries any number of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reference/gl_renderer.h"

namespace fragcheck::reference::mesa {

inline constexpr uint32_t kRequestMagic = 0x514D4346;  // "FCMQ"
inline constexpr uint32_t kResultMagic = 0x524D4346;   // "FCMR"
// 2: texture targets, formats, LOD and compare state, seamless cube filtering; a persistent
// worker that greets with a result frame and then serves requests until end of file.
inline constexpr uint32_t kProtocolVersion = 2;
inline constexpr size_t kHeaderBytes = 16;

/// Largest image side either side accepts; keeps the result size computable and bounded.
inline constexpr int kMaxImageSide = 16384;

std::vector<uint8_t> encode_request(const GlRenderRequest& request);
std::vector<uint8_t> encode_result(const GlRenderResult& result);

/// Both return an empty string on success, else what was wrong (and `out` is unspecified).
/// Every count is checked against the bytes that remain before anything is allocated.
std::string decode_request(std::span<const uint8_t> bytes, GlRenderRequest& out);
std::string decode_result(std::span<const uint8_t> bytes, GlRenderResult& out);

/// Checks the invariants the worker relies on (sizes, counts, enum values, index bounds).
/// Empty when the request is renderable; the parent runs it to fail fast without a process,
/// the worker runs it again because it must not trust its input.
std::string validate_request(const GlRenderRequest& request);

/// Bytes per texel of glTexImage data with this format and type (UNPACK_ALIGNMENT 1), 0 for a
/// pair the protocol does not know.
int texel_bytes(uint32_t format, uint32_t type);

/// "GL_TEXTURE_CUBE_MAP", "GL_RGBA16F", "GL_HALF_FLOAT", ... for the texture enums the protocol
/// accepts; nullptr for any other value.
const char* texture_enum_name(uint32_t value);

/// How long the frame starting at `received` is, header included, once its header is complete:
/// 0 while fewer than kHeaderBytes have arrived, or when the header is wrong (bad magic or
/// version, more than `max_bytes` in all), in which case `error` says why. Lets a reader take
/// one frame off a stream without reading past it.
size_t frame_length(std::span<const uint8_t> received, uint32_t magic, uint64_t max_bytes,
                    std::string& error);

/// Upper bound of encode_result's size for a successful render of `request` plus room for the
/// strings; the parent refuses to buffer more than this from the worker.
size_t max_result_bytes(const GlRenderRequest& request);

}  // namespace fragcheck::reference::mesa
