// Texture lookups: every GLSL ES 1.00 / 3.00 form becomes one TexOp (sampler register, final
// coordinates, lod/bias/gradients, constant offsets) and a Sample instruction. Projective
// forms divide here, so the sampler sees the coordinates the spec's equations use.
#include <glslang/MachineIndependent/localintermediate.h>

#include "frontend/lower.h"

namespace fragcheck::frontend {

using glslang::TIntermTyped;
using glslang::TOperator;
using ir::Op;
using ir::Reg;
using ir::ScalarType;

Value Lowerer::texture(TOperator op, TIntermTyped* node, const std::vector<TIntermTyped*>& args) {
  const glslang::TSourceLoc& loc = node->getLoc();
  const glslang::TSampler& sampler = args[0]->getType().getSampler();
  ir::TexOp t;
  t.loc = builder_.loc();
  switch (sampler.dim) {
    case glslang::Esd2D: t.dim = sampler.arrayed ? ir::SamplerDim::k2DArray : ir::SamplerDim::k2D; break;
    case glslang::Esd3D: t.dim = ir::SamplerDim::k3D; break;
    case glslang::EsdCube: t.dim = ir::SamplerDim::kCube; break;
    default: unsupported("sampler " + std::string(sampler.getString().c_str()), loc);
  }
  if (sampler.isExternal()) unsupported("external samplers", loc);
  t.shadow = sampler.shadow;
  t.result = scalar_of(sampler.type);

  Value s = rvalue(args[0]);
  t.sampler = s.regs[0];
  ir::Precision p = precision_of(node);

  bool proj = op == glslang::EOpTextureProj || op == glslang::EOpTextureProjLod ||
              op == glslang::EOpTextureProjOffset || op == glslang::EOpTextureProjLodOffset ||
              op == glslang::EOpTextureProjGrad || op == glslang::EOpTextureProjGradOffset;
  bool lod = op == glslang::EOpTextureLod || op == glslang::EOpTextureProjLod ||
             op == glslang::EOpTextureLodOffset || op == glslang::EOpTextureProjLodOffset;
  bool grad = op == glslang::EOpTextureGrad || op == glslang::EOpTextureGradOffset ||
              op == glslang::EOpTextureProjGrad || op == glslang::EOpTextureProjGradOffset;
  bool offset = op == glslang::EOpTextureOffset || op == glslang::EOpTextureProjOffset ||
                op == glslang::EOpTextureLodOffset || op == glslang::EOpTextureProjLodOffset ||
                op == glslang::EOpTextureGradOffset || op == glslang::EOpTextureProjGradOffset ||
                op == glslang::EOpTextureFetchOffset;
  bool fetch = op == glslang::EOpTextureFetch || op == glslang::EOpTextureFetchOffset;
  bool size = op == glslang::EOpTextureQuerySize;

  // How many coordinates the lookup uses (plus the shadow reference).
  int dims = t.dim == ir::SamplerDim::k2D ? 2 : 3;
  size_t next = 1;
  if (size) {
    t.kind = ir::TexKind::kSize;
    if (args.size() > 1) t.lod_or_bias = convert_scalar(rvalue(args[1]).regs[0], ScalarType::kInt, p);
    else t.lod_or_bias = builder_.const_int(0);
  } else {
    Value coord = rvalue(args[next++]);
    set_loc(loc);
    std::vector<Reg> cs = coord.regs;
    if (proj) {  // divide by the last component
      Reg q = cs.back();
      size_t used = size_t(dims) + (t.shadow ? 1 : 0);
      std::vector<Reg> div;
      for (size_t k = 0; k < used && k + 1 < cs.size(); ++k)
        div.push_back(emit(Op::kFDiv, ScalarType::kFloat, p, cs[k], q));
      if (t.shadow && cs.size() == 4 && used == 3) div[2] = emit(Op::kFDiv, ScalarType::kFloat, p, cs[2], q);
      cs = div;
    }
    if (cs.size() > 4) fail("too many texture coordinates", loc);
    t.coord_count = uint8_t(cs.size());
    for (size_t k = 0; k < cs.size(); ++k) t.coord[k] = cs[k];
    if (fetch) {
      t.kind = ir::TexKind::kFetch;
      // texelFetch(s, P, lod) and texelFetchOffset(s, P, lod, offset) on every sampler type
      // (GLSL ES 3.00 §8.8): the argument after P is the lod unless it is the last one of an
      // offset form (desktop forms without a lod).
      if (next < args.size() && !(offset && next + 1 == args.size()))
        t.lod_or_bias = convert_scalar(rvalue(args[next++]).regs[0], ScalarType::kInt, p);
    } else if (lod) {
      t.kind = ir::TexKind::kLod;
      t.lod_or_bias = rvalue(args[next++]).regs[0];
    } else if (grad) {
      t.kind = ir::TexKind::kGrad;
      Value dx = rvalue(args[next++]);
      Value dy = rvalue(args[next++]);
      for (size_t k = 0; k < dx.regs.size() && k < 3; ++k) t.ddx[k] = dx.regs[k];
      for (size_t k = 0; k < dy.regs.size() && k < 3; ++k) t.ddy[k] = dy.regs[k];
    }
    if (offset && next < args.size()) {
      glslang::TIntermConstantUnion* cu = args[next]->getAsConstantUnion();
      if (!cu) fail("texture offset must be a constant expression", loc);
      for (int k = 0; k < cu->getConstArray().size() && k < 3; ++k) t.offset[k] = cu->getConstArray()[k].getIConst();
      ++next;
    }
    if (!fetch && !lod && !grad && next < args.size()) {
      t.kind = ir::TexKind::kBias;
      t.lod_or_bias = rvalue(args[next++]).regs[0];
    }
  }
  set_loc(loc, record_origin(loc, true));
  uint32_t index = uint32_t(m_.tex_ops.size());
  m_.tex_ops.push_back(t);
  ScalarType rt = size ? ScalarType::kInt : t.result;
  Reg first = builder_.sample(index, rt, p);
  ir::Type type = convert_type(node->getType(), loc);
  Value out = make_value(type, p);
  for (uint32_t k = 0; k < type.slot_count(); ++k) out.regs.push_back(first + k);
  return out;
}

}  // namespace fragcheck::frontend
