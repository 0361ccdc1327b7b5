// Fuzz target: the OBJ loader's parser, and smooth normals for what it accepts.
#include <string_view>

#include "fuzz_input.h"
#include "mesh/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  mesh::Mesh m;
  std::string error;
  if (mesh::parse_obj(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj", &m, &error) &&
      m.normals.empty())
    mesh::compute_smooth_normals(m);
  return 0;
}
