// Calls a function of the emitted header: exit 0 when it computes what the shader says.
#include <cstdio>

#include "lighting.hpp"

int main() {
  const glm::vec3 r = lighting::reinhard(glm::vec3(0, 1, 3));
  const bool ok = r == glm::vec3(0, 0.5f, 0.75f);
  std::printf("reinhard(0, 1, 3) = (%g, %g, %g): %s\n", r.x, r.y, r.z, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
