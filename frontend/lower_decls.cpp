// Symbols, types and stage interfaces: glslang TTypes become ir::Types, each symbol gets its
// register range the first time it is seen (locals have no declaration node), and uniforms,
// attributes, varyings, outputs and built-in variables become the module's interface lists.
#include <glslang/MachineIndependent/localintermediate.h>

#include <bit>

#include "frontend/lower.h"
#include "frontend/source_locate.h"
#include "base/check.h"

namespace fragcheck::frontend {

using glslang::TIntermSymbol;
using glslang::TType;

ir::ScalarType scalar_of(glslang::TBasicType bt) {
  switch (bt) {
    case glslang::EbtFloat:
    case glslang::EbtDouble:
    case glslang::EbtFloat16: return ir::ScalarType::kFloat;
    case glslang::EbtInt:
    case glslang::EbtInt8:
    case glslang::EbtInt16:
    case glslang::EbtInt64: return ir::ScalarType::kInt;
    case glslang::EbtUint:
    case glslang::EbtUint8:
    case glslang::EbtUint16:
    case glslang::EbtUint64: return ir::ScalarType::kUint;
    case glslang::EbtBool: return ir::ScalarType::kBool;
    default: return ir::ScalarType::kFloat;
  }
}

ir::Type Lowerer::convert_type(const TType& t, const glslang::TSourceLoc& loc) {
  if (t.isArray()) {
    TType elem(t, 0);
    ir::Type e = convert_type(elem, loc);
    int size = t.getOuterArraySize();
    if (t.isUnsizedArray() || size <= 0) size = std::max(1, t.getImplicitArraySize());
    uint64_t total = uint64_t(size) * std::max<uint32_t>(1, e.slot_count());
    if (total > max_registers_) fail("array of " + std::to_string(size) + " elements is too large (limit " + std::to_string(max_registers_) + " scalars)", loc);
    return ir::Type::array_of(e, uint32_t(size));
  }
  switch (t.getBasicType()) {
    case glslang::EbtVoid: return ir::Type{};
    case glslang::EbtSampler: {
      const glslang::TSampler& s = t.getSampler();
      ir::Type r;
      r.kind = ir::Type::Kind::kSampler;
      r.scalar = scalar_of(s.type);
      r.sampler_shadow = s.shadow;
      switch (s.dim) {
        case glslang::Esd2D: r.sampler_dim = s.arrayed ? ir::SamplerDim::k2DArray : ir::SamplerDim::k2D; break;
        case glslang::Esd3D: r.sampler_dim = ir::SamplerDim::k3D; break;
        case glslang::EsdCube: r.sampler_dim = ir::SamplerDim::kCube; break;
        default: unsupported("sampler type " + std::string(s.getString().c_str()), loc);
      }
      return r;
    }
    case glslang::EbtStruct:
    case glslang::EbtBlock: {
      auto fields = std::make_shared<std::vector<ir::StructField>>();
      uint64_t total = 0;
      for (const glslang::TTypeLoc& tl : *t.getStruct()) {
        ir::StructField f;
        f.name = tl.type->getFieldName().c_str();
        f.type = convert_type(*tl.type, tl.loc);
        f.precision = convert_precision(tl.type->getQualifier());
        total += f.type.slot_count();
        fields->push_back(std::move(f));
      }
      if (total > max_registers_) fail("struct is too large", loc);
      ir::Type r;
      r.kind = ir::Type::Kind::kStruct;
      r.fields = fields;
      r.struct_name = t.getTypeName().c_str();
      return r;
    }
    case glslang::EbtFloat:
    case glslang::EbtInt:
    case glslang::EbtUint:
    case glslang::EbtBool:
      break;
    default:
      unsupported("type " + std::string(t.getBasicTypeString().c_str()), loc);
  }
  ir::ScalarType s = scalar_of(t.getBasicType());
  if (t.isMatrix()) return ir::Type::matrix_of(t.getMatrixCols(), t.getMatrixRows());
  if (t.getVectorSize() > 1) return ir::Type::vector_of(s, t.getVectorSize());
  return ir::Type::scalar_of(s);
}

ir::Precision Lowerer::convert_precision(const glslang::TQualifier& q) const {
  switch (q.precision) {
    case glslang::EpqLow: return ir::Precision::kLow;
    case glslang::EpqMedium: return ir::Precision::kMedium;
    case glslang::EpqHigh: return ir::Precision::kHigh;
    default: return ir::Precision::kNone;
  }
}

ir::Precision Lowerer::precision_of(const glslang::TIntermTyped* n) const {
  ir::Precision p = convert_precision(n->getType().getQualifier());
  if (p == ir::Precision::kNone && !m_.es) return ir::Precision::kHigh;  // desktop is highp
  return p;
}

VarInfo* Lowerer::find_symbol(long long id) {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    auto f = it->locals.find(id);
    if (f != it->locals.end()) return &f->second;
  }
  auto g = globals_.find(id);
  return g == globals_.end() ? nullptr : &g->second;
}

VarInfo& Lowerer::symbol(const TIntermSymbol* s) {
  VarInfo* v = find_symbol(s->getId());
  if (!v) v = &create_symbol(s);
  if (v->interface_index >= 0) {
    std::vector<ir::InterfaceVar>* list = v->cls == ir::RegClass::kUniform ? &m_.uniforms
                                          : v->cls == ir::RegClass::kOutput ? &m_.outputs
                                                                           : &m_.inputs;
    (*list)[v->interface_index].static_use = true;
  }
  return *v;
}

namespace {

ir::Builtin builtin_of(const TType& t, const std::string& name) {
  switch (t.getQualifier().builtIn) {
    case glslang::EbvPosition: return ir::Builtin::kPosition;
    case glslang::EbvPointSize: return ir::Builtin::kPointSize;
    case glslang::EbvVertexId:
    case glslang::EbvVertexIndex: return ir::Builtin::kVertexId;
    case glslang::EbvInstanceId:
    case glslang::EbvInstanceIndex: return ir::Builtin::kInstanceId;
    case glslang::EbvFragCoord: return ir::Builtin::kFragCoord;
    case glslang::EbvFace: return ir::Builtin::kFrontFacing;
    case glslang::EbvPointCoord: return ir::Builtin::kPointCoord;
    case glslang::EbvFragColor: return ir::Builtin::kFragColor;
    case glslang::EbvFragData: return ir::Builtin::kFragData;
    case glslang::EbvFragDepth: return ir::Builtin::kFragDepth;
    default: break;
  }
  if (name == "gl_FragColor") return ir::Builtin::kFragColor;
  if (name == "gl_FragData") return ir::Builtin::kFragData;
  return ir::Builtin::kNone;
}

}  // namespace

glslang::TSourceLoc Lowerer::declaration_loc(const TIntermSymbol* s) const {
  glslang::TSourceLoc loc = s->getLoc();
  if (loc.line > 0) return loc;
  TextPos p = find_declaration(source_, s->getName().c_str());
  if (p.found()) {
    loc.line = p.line;
    loc.column = p.column;
  }
  return loc;
}

VarInfo& Lowerer::create_symbol(const TIntermSymbol* s) {
  const TType& t = s->getType();
  const glslang::TSourceLoc loc = declaration_loc(s);
  std::string name = s->getName().c_str();
  VarInfo v;
  try {
    v.type = convert_type(t, loc);
  } catch (const LowerError& e) {
    // Name the variable, and for a local (created at its first use: a declaration without
    // initializer leaves no node) point at the declaration before that use.
    glslang::TSourceLoc at = e.loc;
    if (s->getLoc().line > 0) {
      TextPos p = find_name_before(source_, name, loc.line > 0 && loc.column > 1 ? loc.line : loc.line - 1,
                                   loc.column > 1 ? loc.column - 1 : 0);
      if (p.found()) {
        at.line = p.line;
        at.column = p.column;
      }
    }
    throw LowerError("'" + name + "' : " + e.what(), at, e.link_error);
  }
  v.precision = convert_precision(t.getQualifier());
  if (v.precision == ir::Precision::kNone && !m_.es) v.precision = ir::Precision::kHigh;
  auto storage = t.getQualifier().storage;
  bool global = true;
  ir::InterfaceVar iv;
  iv.name = name;
  iv.type = v.type;
  iv.precision = v.precision;
  iv.builtin = builtin_of(t, name);
  if (t.getQualifier().hasLocation()) iv.location = int(t.getQualifier().layoutLocation);
  if (t.getQualifier().flat) iv.interpolation = ir::Interpolation::kFlat;
  if (t.getQualifier().nopersp) iv.interpolation = ir::Interpolation::kNoPerspective;
  std::vector<ir::InterfaceVar>* list = nullptr;

  switch (storage) {
    case glslang::EvqConst: {
      Value c = constant_value(t, s->getConstArray(), loc, true);
      v.first = c.regs.empty() ? ir::kNoReg : c.regs[0];
      v.cls = ir::RegClass::kConstant;
      break;
    }
    case glslang::EvqUniform:
      if (name == "gl_DepthRange") {
        // The default glDepthRange(0, 1): near, far, diff. fragcheck has no API to change it.
        const float range[3] = {0.0f, 1.0f, 1.0f};
        v.first = builder_.new_regs(v.type, ir::Precision::kHigh, ir::RegClass::kConstant);
        for (uint32_t k = 0; k < 3; ++k) m_.regs[v.first + k].const_bits = std::bit_cast<uint32_t>(range[k]);
        v.cls = ir::RegClass::kConstant;
        break;
      }
      v.cls = ir::RegClass::kUniform;
      list = &m_.uniforms;
      if (!s->getConstArray().empty()) {  // desktop uniform initializer
        Value init = constant_value(t, s->getConstArray(), loc, false);
        for (ir::Reg r : init.regs) iv.initializer.push_back(m_.regs[r].const_bits);
      }
      break;
    case glslang::EvqVaryingIn:
    case glslang::EvqFragCoord:
    case glslang::EvqFace:
    case glslang::EvqPointCoord:
    case glslang::EvqVertexId:
    case glslang::EvqInstanceId:
      v.cls = ir::RegClass::kInput;
      list = &m_.inputs;
      break;
    case glslang::EvqVaryingOut:
    case glslang::EvqPosition:
    case glslang::EvqPointSize:
    case glslang::EvqFragColor:
    case glslang::EvqFragDepth:
      v.cls = ir::RegClass::kOutput;
      list = &m_.outputs;
      break;
    case glslang::EvqGlobal:
      v.cls = ir::RegClass::kVariable;
      break;
    case glslang::EvqTemporary:
    case glslang::EvqIn:
    case glslang::EvqOut:
    case glslang::EvqInOut:
    case glslang::EvqConstReadOnly:
      v.cls = ir::RegClass::kVariable;
      global = false;
      break;
    default:
      unsupported(std::string("storage qualifier '") + t.getStorageQualifierString() + "' of " + name, loc);
  }
  if (v.cls != ir::RegClass::kConstant) {
    v.first = builder_.new_variable(name, v.type, v.precision, v.cls);
    if (global) m_.vars.back().global = true;
    if (v.first == ir::kNoReg && v.type.slot_count() == 0) v.first = ir::kNoReg;
  }
  check_limits(loc);
  bool is_block = t.getBasicType() == glslang::EbtBlock;
  if (list && is_block && list == &m_.uniforms) {
    // A uniform block's members are set by their GL names: "member" for an anonymous block,
    // "Block.member" (the block's type name) otherwise, "Block[i].member" for block arrays.
    std::string block = t.getTypeName().c_str();
    bool anonymous = name.rfind("anon@", 0) == 0;
    uint32_t count = v.type.is_array() ? v.type.array_size : 1;
    const ir::Type& bt = v.type.is_array() ? *v.type.element : v.type;
    uint32_t offset = 0;
    for (uint32_t e = 0; e < count; ++e) {
      std::string prefix = anonymous ? "" : block + (v.type.is_array() ? "[" + std::to_string(e) + "]" : "") + ".";
      for (const ir::StructField& f : *bt.fields) {
        ir::InterfaceVar member = iv;
        member.name = prefix + f.name;
        member.type = f.type;
        member.precision = f.precision;
        member.first = v.first + offset;
        member.static_use = true;
        offset += f.type.slot_count();
        list->push_back(member);
      }
    }
  } else if (list) {
    iv.first = v.first;
    v.interface_index = int(list->size());
    list->push_back(iv);
  }
  auto& map = global || frames_.empty() ? globals_ : frames_.back().locals;
  return map[s->getId()] = v;
}

void Lowerer::declare_linker_objects(glslang::TIntermAggregate* objects) {
  if (!objects) return;
  for (TIntermNode* n : objects->getSequence()) {
    TIntermSymbol* s = n->getAsSymbolNode();
    if (!s) continue;
    auto storage = s->getType().getQualifier().storage;
    if (storage == glslang::EvqConst || storage == glslang::EvqGlobal) continue;  // lazily
    if (s->getType().getBasicType() == glslang::EbtBlock && !s->getType().isStruct()) continue;
    if (!find_symbol(s->getId())) create_symbol(s);
  }
}

Value Lowerer::constant_value(const TType& type, const glslang::TConstUnionArray& c,
                              const glslang::TSourceLoc& loc, bool contiguous) {
  Value v;
  v.type = convert_type(type, loc);
  v.precision = convert_precision(type.getQualifier());
  uint32_t n = v.type.slot_count();
  if (uint32_t(c.size()) < n) fail("constant has fewer components than its type", loc);
  if (contiguous && n > 1) {
    ir::Reg first = builder_.new_regs(v.type, ir::Precision::kNone, ir::RegClass::kConstant);
    check_limits(loc);
    for (uint32_t k = 0; k < n; ++k) v.regs.push_back(first + k);
  }
  for (uint32_t k = 0; k < n; ++k) {
    const glslang::TConstUnion& u = c[int(k)];
    ir::ScalarType st = v.type.slot_scalar(k);
    uint32_t bits = 0;
    double d = 0;
    switch (u.getType()) {
      case glslang::EbtFloat:
      case glslang::EbtDouble: d = u.getDConst(); break;
      case glslang::EbtInt: d = u.getIConst(); break;
      case glslang::EbtUint: d = u.getUConst(); break;
      case glslang::EbtBool: d = u.getBConst() ? 1 : 0; break;
      default: unsupported("constant of this type", loc);
    }
    switch (st) {
      case ir::ScalarType::kFloat: bits = std::bit_cast<uint32_t>(float(d)); break;
      case ir::ScalarType::kInt:
        bits = u.getType() == glslang::EbtUint ? u.getUConst() : uint32_t(int32_t(d));
        break;
      case ir::ScalarType::kUint:
        bits = u.getType() == glslang::EbtInt ? uint32_t(u.getIConst()) : uint32_t(int64_t(d));
        break;
      case ir::ScalarType::kBool: bits = d != 0 ? 1u : 0u; break;
    }
    if (contiguous && n > 1) {
      m_.regs[v.regs[k]].const_bits = bits;
    } else {
      v.regs.push_back(builder_.const_bits(st, bits));
    }
  }
  return v;
}

}  // namespace fragcheck::frontend
