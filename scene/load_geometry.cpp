// The scene's geometry section: inline vertex lists, the full-screen quad, generated surfaces
// (plane, UV sphere, torus) and OBJ meshes. Generated surfaces also record their analytic
// shape so that the ray-casting oracle can intersect exactly what was tessellated.
#include <cmath>

#include "scene/fields.h"
#include "mesh/generated_geometry.h"
#include "mesh/obj_loader.h"

namespace fragcheck::scene::detail {

using nlohmann::json;

namespace {

/// Shader attribute names for a mesh's position, normal and texcoord; "" drops one.
struct MeshAttributeNames {
  std::string position = "position", normal = "normal", texcoord = "texcoord";
};

bool attribute_names(SceneErrors& err, const json& g, MeshAttributeNames* names) {
  if (!g.contains("attributes")) return true;
  const json& a = g["attributes"];
  if (!a.is_object()) {
    err.error({"geometry", "attributes"}, "geometry.attributes must map position/normal/texcoord to attribute names");
    return false;
  }
  for (auto it = a.begin(); it != a.end(); ++it) {
    std::string* slot = it.key() == "position" ? &names->position
                        : it.key() == "normal" ? &names->normal
                        : it.key() == "texcoord" ? &names->texcoord
                                                 : nullptr;
    if (!slot || !(it.value().is_string() || it.value().is_null())) {
      err.error({"geometry", "attributes", it.key()},
                "geometry.attributes." + it.key() + ": generated geometry has position, normal and texcoord, each "
                "mapped to an attribute name (or null to leave it out)");
      return false;
    }
    *slot = it.value().is_null() ? "" : it.value().get<std::string>();
  }
  return true;
}

void take_mesh(const mesh::Mesh& mesh, const MeshAttributeNames& names, Scene* out) {
  out->topology = interp::Topology::kTriangles;
  out->vertex_count = uint32_t(mesh.vertex_count());
  out->indices = mesh.indices;
  out->attribs.clear();
  auto add = [&](const std::string& name, int components, const std::vector<float>& data) {
    if (!name.empty() && !data.empty()) out->attribs.push_back({name, components, data});
  };
  add(names.position, 3, mesh.positions);
  add(names.normal, 3, mesh.normals);
  add(names.texcoord, 2, mesh.texcoords);
}

/// Segment counts: an explicit pair, else derived from one "tessellation" figure N (the
/// sweep's parameter): N around the main circle, N/2 across it.
bool segments(SceneErrors& err, const json& g, const char* a_key, const char* b_key, int b_min, Scene* scene,
              int* a, int* b) {
  int64_t n, x, y;
  if (!int_field(err, g, {"geometry", "tessellation"}, 32, 3, 4096, &n)) return false;
  if (!int_field(err, g, {"geometry", a_key}, n, 3, 4096, &x) ||
      !int_field(err, g, {"geometry", b_key}, std::max<int64_t>(b_min, n / 2), b_min, 4096, &y))
    return false;
  scene->tessellation = int(n);
  *a = int(x);
  *b = int(y);
  return true;
}

bool generated(SceneErrors& err, const json& g, const std::string& type, Scene* scene) {
  MeshAttributeNames names;
  if (!attribute_names(err, g, &names)) return false;
  mesh::Mesh mesh;
  std::string why;
  bool ok = false;
  if (type == "sphere") {
    double r;
    int slices, stacks;
    if (!number_field(err, g, {"geometry", "radius"}, 1, &r, true) ||
        !segments(err, g, "slices", "stacks", 2, scene, &slices, &stacks))
      return false;
    ok = mesh::make_uv_sphere(float(r), slices, stacks, &mesh, &why);
    scene->shape.kind = AnalyticShape::Kind::kSphere;
    scene->shape.radius = double(float(r));
  } else if (type == "torus") {
    double R, r;
    int ring, tube;
    if (!number_field(err, g, {"geometry", "major_radius"}, 1, &R, true) ||
        !number_field(err, g, {"geometry", "minor_radius"}, 0.25, &r, true) ||
        !segments(err, g, "ring_segments", "tube_segments", 3, scene, &ring, &tube))
      return false;
    ok = mesh::make_torus(float(R), float(r), ring, tube, &mesh, &why);
    scene->shape.kind = AnalyticShape::Kind::kTorus;
    scene->shape.major_radius = double(float(R));
    scene->shape.minor_radius = double(float(r));
  } else if (type == "plane") {
    glm::dvec2 size{2, 2};
    if (g.contains("size")) {
      const json& s = g["size"];
      if (!s.is_array() || s.size() != 2 || !s[0].is_number() || !s[1].is_number() ||
          !(s[0].get<double>() > 0) || !(s[1].get<double>() > 0) || !std::isfinite(s[0].get<double>()) ||
          !std::isfinite(s[1].get<double>())) {
        err.error({"geometry", "size"}, "geometry.size must be two positive numbers");
        return false;
      }
      size = {s[0].get<double>(), s[1].get<double>()};
    }
    int64_t n;
    if (!int_field(err, g, {"geometry", "tessellation"}, 1, 1, 4096, &n)) return false;
    scene->tessellation = int(n);
    ok = mesh::make_plane(glm::vec2(size), int(n), &mesh, &why);
    scene->shape.kind = AnalyticShape::Kind::kPlane;
    scene->shape.size = glm::dvec2(glm::vec2(size));
  } else {  // obj
    if (!g.contains("file") || !g["file"].is_string()) {
      err.error({"geometry", "file"}, "an obj geometry needs a \"file\"");
      return false;
    }
    std::string file = resolve(scene->path, g["file"].get<std::string>());
    std::string normals = g.value("normals", "file");
    if (normals != "file" && normals != "smooth") {
      err.error({"geometry", "normals"}, "geometry.normals must be file (as the OBJ has them) or smooth (computed)");
      return false;
    }
    if (!mesh::load_obj(file, &mesh, &why)) {
      err.error({"geometry", "file"}, "geometry.file: " + why);
      return false;
    }
    if (normals == "smooth" || mesh.normals.empty()) mesh::compute_smooth_normals(mesh);
    ok = true;
  }
  if (!ok) {
    err.error({"geometry", "type"}, "geometry (" + type + "): " + why);
    return false;
  }
  if (mesh.vertex_count() > kMaxVertices) {
    err.error({"geometry", "type"}, "geometry has too many vertices (limit " + std::to_string(kMaxVertices) + ")");
    return false;
  }
  take_mesh(mesh, names, scene);
  return true;
}

bool inline_vertices(SceneErrors& err, const json& g, const std::string& type, Scene* scene) {
  std::vector<std::string> field;
  scene->topology = type == "triangles" ? interp::Topology::kTriangles
                    : type == "triangle_strip" ? interp::Topology::kTriangleStrip
                                               : interp::Topology::kTriangleFan;
  const json& attrs = g.value("attributes", json::object());
  uint32_t count = 0;
  bool first = true;
  for (auto it = attrs.begin(); it != attrs.end(); ++it) {
    interp::VertexAttrib a;
    a.name = it.key();
    field = {"attributes", a.name};
    int64_t components = 0;
    if (!it.value().is_object()) {
      err.error(field, "attribute '" + a.name + "' must be an object with \"components\" and \"data\"");
      return false;
    }
    if (!int_field(err, it.value(), {"attributes", a.name, "components"}, 4, 1, 16, &components)) return false;
    a.components = int(components);
    if (!it.value().contains("data") || !it.value()["data"].is_array()) {
      err.error(field, "attribute '" + a.name + "' needs a \"data\" array");
      return false;
    }
    for (const json& x : it.value().at("data")) {
      if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > 3.4028234663852886e38) {
        err.error(field, "attribute '" + a.name + "' has a non-numeric or non-finite value");
        return false;
      }
      a.data.push_back(x.get<float>());
    }
    if (a.data.size() % size_t(a.components)) {
      err.error(field, "attribute '" + a.name + "' has " + std::to_string(a.data.size()) +
                           " values, not a multiple of its " + std::to_string(a.components) + " components");
      return false;
    }
    uint32_t n = uint32_t(a.data.size() / size_t(a.components));
    if (!first && n != count) {
      err.error(field, "attribute '" + a.name + "' has " + std::to_string(n) + " vertices, others have " + std::to_string(count));
      return false;
    }
    count = n;
    first = false;
    scene->attribs.push_back(std::move(a));
  }
  if (count > kMaxVertices) {
    err.error("attributes", "too many vertices (limit " + std::to_string(kMaxVertices) + ")");
    return false;
  }
  scene->vertex_count = count;
  field = {"geometry", "indices"};
  if (g.contains("indices")) {
    if (!g["indices"].is_array()) {
      err.error(field, "indices must be an array of integers");
      return false;
    }
    for (const json& x : g["indices"]) {
      if (!x.is_number_integer()) {
        err.error(field, "index " + x.dump() + " is not an integer");
        return false;
      }
      int64_t i = x.is_number_unsigned() && x.get<uint64_t>() > uint64_t(INT64_MAX) ? INT64_MAX : x.get<int64_t>();
      if (i < 0 || uint64_t(i) >= count) {
        err.error("indices", "index " + std::to_string(i) + " is outside the " + std::to_string(count) + " vertices");
        return false;
      }
      scene->indices.push_back(uint32_t(i));
    }
  }
  return true;
}

}  // namespace

bool parse_geometry(SceneErrors& err, const json& g, Scene* scene) {
  if (!g.is_object()) {
    err.error("geometry", "geometry must be an object");
    return false;
  }
  std::string type = g.value("type", "triangles");
  if (type == "fullscreen_quad") {
    // Two triangles covering NDC [-1,1]^2, with texture coordinates [0,1]^2.
    interp::VertexAttrib pos{g.value("position", "position"), 4, {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1}};
    interp::VertexAttrib tc{g.value("texcoord", "texcoord"), 2, {0, 0, 1, 0, 0, 1, 1, 1}};
    scene->attribs = {pos, tc};
    scene->indices = {0, 1, 2, 2, 1, 3};
    scene->vertex_count = 4;
    return true;
  }
  if (type == "triangles" || type == "triangle_strip" || type == "triangle_fan")
    return inline_vertices(err, g, type, scene);
  if (type == "sphere" || type == "torus" || type == "plane" || type == "obj") return generated(err, g, type, scene);
  err.error({"geometry", "type"}, "unknown geometry type '" + type +
                                      "' (fullscreen_quad, triangles, triangle_strip, triangle_fan, plane, sphere, torus, obj)");
  return false;
}

}  // namespace fragcheck::scene::detail
