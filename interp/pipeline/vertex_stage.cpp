// The vertex stage (vertex_stage.h): batches of up to 64 distinct vertices, one per lane.
// Each distinct id runs once, however many triangles share it (about six in a closed mesh),
// and primitive assembly looks the results up by id.
#include "interp/pipeline/vertex_stage.h"
#include "interp/pipeline/findings.h"

#include <algorithm>
#include <bit>
#include <exception>

#include "interp/executor.h"
#include "interp/pipeline/stage_setup.h"
#include "interp/policy.h"

namespace fragcheck::interp::pipeline {

namespace {

/// A vertex shader input and the draw's data for it (nullptr: none, defaults apply).
struct AttribSource {
  const ir::InterfaceVar* in;
  const VertexAttrib* data;
};

VaryingLayout layout_of(const ir::Module& vs) {
  VaryingLayout layout;
  for (const ir::InterfaceVar& o : vs.outputs) {
    if (o.builtin == ir::Builtin::kPosition) {
      layout.position = o.first;
      continue;
    }
    if (o.builtin != ir::Builtin::kNone) continue;
    layout.outputs.push_back({o.first, o.type.slot_count(), layout.floats, ir::varying_link_name(o.name)});
    layout.floats += o.type.slot_count();
  }
  return layout;
}

std::vector<AttribSource> attrib_sources(const ir::Module& vs, const DrawCall& call) {
  std::vector<AttribSource> sources;
  for (const ir::InterfaceVar& in : vs.inputs) {
    const VertexAttrib* a = nullptr;
    for (const VertexAttrib& va : call.attribs)
      if (va.name == in.name) a = &va;
    sources.push_back({&in, a});
  }
  return sources;
}

/// Fills the input registers of all 64 lanes: lane l < n gets vertex ids[base + l]; the lanes
/// past n read vertex 0, masked off but deterministic.
void fetch_attribs(StageExecutor& ex, const std::vector<AttribSource>& sources,
                   const std::vector<uint32_t>& ids, size_t base, size_t n) {
  for (const AttribSource& as : sources) {
    const ir::InterfaceVar& in = *as.in;
    if (in.first == ir::kNoReg) continue;
    uint32_t slots = in.type.slot_count();
    for (uint32_t k = 0; k < slots; ++k) {
      uint32_t* r = ex.reg(in.first + k);
      ir::ScalarType st = in.type.slot_scalar(k);
      for (size_t l = 0; l < kLanes; ++l) {
        float v;
        uint32_t id = l < n ? ids[base + l] : 0;
        if (in.builtin == ir::Builtin::kVertexId) {
          r[l] = id;
          continue;
        }
        if (in.builtin == ir::Builtin::kInstanceId) {
          r[l] = 0;
          continue;
        }
        // Component k of the vertex's data; absent vector components default to (0, 0, 0, 1)
        // as GL's current attribute value does. Matrices take all their columns in order.
        int comps = as.data ? as.data->components : 0;
        uint32_t comp = k;
        if (as.data && int(comp) < comps && size_t(id) * comps + comp < as.data->data.size())
          v = as.data->data[size_t(id) * comps + comp];
        else
          v = (comp == 3 && !in.type.is_matrix()) ? 1.0f : 0.0f;
        if (st == ir::ScalarType::kFloat) r[l] = std::bit_cast<uint32_t>(v);
        else if (st == ir::ScalarType::kInt) r[l] = uint32_t(int32_t(v));
        else if (st == ir::ScalarType::kUint) r[l] = uint32_t(v);
        else r[l] = v != 0.0f;
      }
    }
  }
}

/// Copies lane l < n out as vertex out[base + l].
void store_vertices(StageExecutor& ex, const VaryingLayout& layout, size_t base, size_t n,
                    std::vector<Vertex>& out) {
  for (size_t l = 0; l < n; ++l) {
    Vertex& v = out[base + l];
    for (int k = 0; k < 4; ++k) v.clip[k] = layout.position != ir::kNoReg ? ex.freg(layout.position + k)[l] : 0.0f;
    v.varyings.resize(layout.floats);
    for (const auto& m : layout.outputs)
      for (uint32_t k = 0; k < m.count; ++k) v.varyings[m.offset + k] = std::bit_cast<float>(ex.reg(m.vs_first + k)[l]);
  }
}

}  // namespace

int VaryingLayout::offset_of(const std::string& name) const {
  int off = -1;
  for (const Output& m : outputs)
    if (m.link_name == name) off = int(m.offset);
  return off;
}

const Vertex& ShadedVertices::of(uint32_t id) const {
  return vertices[size_t(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin())];
}

std::vector<uint32_t> vertex_ids(const DrawCall& call) {
  std::vector<uint32_t> ids;
  for (uint32_t k = 0; k < call.count; ++k) {
    uint32_t i = call.first + k;
    ids.push_back(call.indices.empty() ? i : (i < call.indices.size() ? call.indices[i] : 0));
  }
  return ids;
}

bool run_vertex_stage(const Program& prog, const DrawCall& call, const RenderState& state, StageKernelFn kernel,
                      const std::vector<uint32_t>& ids, ShadedVertices* out, DrawResult* result) {
  out->ids = ids;
  std::sort(out->ids.begin(), out->ids.end());
  out->ids.erase(std::unique(out->ids.begin(), out->ids.end()), out->ids.end());
  const ir::Module& vs = prog.vertex();
  std::unique_ptr<StageExecutor> executor = make_executor(prog.compiled_vertex(), state.budget);
  StageExecutor& ex = *executor;
  bind_stage(ex, vs, call, state, kernel);
  out->layout = layout_of(vs);
  const std::vector<AttribSource> sources = attrib_sources(vs, call);
  const std::vector<uint32_t>& unique = out->ids;
  out->vertices.resize(unique.size());
  for (size_t base = 0; base < unique.size(); base += kLanes) {
    size_t n = std::min<size_t>(kLanes, unique.size() - base);
    fetch_attribs(ex, sources, unique, base, n);
    uint64_t active = n == kLanes ? ~0ull : ((1ull << n) - 1);
    int vertex_ids[kLanes];
    if (!vs.checks.empty()) {
      for (size_t l = 0; l < n; ++l) vertex_ids[l] = int(unique[base + l]);
      ex.set_lane_context(active, vertex_ids, nullptr, base);
    }
    try {
      ex.run(active);
    } catch (const RuntimeError& e) {
      result->ok = false;
      result->diagnostics.push_back(runtime_diagnostic(vs, e));
      return false;
    } catch (const std::exception& e) {
      result->ok = false;
      result->diagnostics.push_back(module_error(vs, std::string("internal error in the vertex stage: ") + e.what()));
      return false;
    }
    store_vertices(ex, out->layout, base, n, out->vertices);
  }
  report_findings(vs, ex.check_counts(), state, result);
  return true;
}

}  // namespace fragcheck::interp::pipeline
