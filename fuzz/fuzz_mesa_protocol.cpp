// Fuzz target: the Mesa worker protocol's decoders (reference/mesa/protocol.h), on the bytes a
// misbehaving worker or parent could send: frame lengths, requests (then validated, as the
// worker does before rendering) and results.
#include <span>
#include <string>

#include "fuzz_input.h"
#include "reference/mesa/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck::reference;
  const std::span<const uint8_t> bytes(data, size);
  std::string error;
  mesa::frame_length(bytes, mesa::kRequestMagic, uint64_t(1) << 30, error);
  mesa::frame_length(bytes, mesa::kResultMagic, uint64_t(1) << 30, error);
  GlRenderRequest request;
  if (mesa::decode_request(bytes, request).empty()) {
    mesa::validate_request(request);
    mesa::max_result_bytes(request);
    GlRenderRequest again;
    mesa::decode_request(mesa::encode_request(request), again);
  }
  GlRenderResult result;
  if (mesa::decode_result(bytes, result).empty()) {
    GlRenderResult again;
    mesa::decode_result(mesa::encode_result(result), again);
  }
  return 0;
}
