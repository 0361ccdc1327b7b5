// The emitted C++ against the interpreter, bit for bit: every function of the test shaders
// (tests/codegen/shaders, emitted at build time with --entry-table) runs on the same inputs
// in both, 64 lanes per interpreter batch, edge values mixed with random ones. Float
// outputs compare bit for bit except that any NaN matches any NaN (see below).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "codegen/header/entry_table.h"
#include "codegen_generated/control.hpp"
#include "codegen_generated/control_fp64.hpp"
#include "codegen_generated/data.hpp"
#include "codegen_generated/data_fp64.hpp"
#include "codegen_generated/float_ops.hpp"
#include "codegen_generated/float_ops_fp64.hpp"
#include "codegen_generated/int_ops.hpp"
#include "codegen_generated/int_ops_fp64.hpp"
#include "codegen_generated/mediump_ops_es_min.hpp"
#include "codegen_generated/mediump_ops_fp16.hpp"
#include "frontend/frontend.h"
#include "interp/compiled_stage.h"
#include "interp/executor.h"
#include "interp/policy.h"

namespace fragcheck {
namespace {

struct EntryRef {
  const char* signature;
  void (*call)(const uint32_t*, uint32_t*, const uint32_t*);
};

template <class Table>
std::vector<EntryRef> entries_of(const Table& t) {
  std::vector<EntryRef> out;
  for (const auto& e : t) out.push_back(EntryRef{e.signature, e.call});
  return out;
}

std::string read_shader(const std::string& name) {
  std::ifstream in(std::string(FRAGCHECK_SOURCE_DIR) + "/tests/codegen/shaders/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Inputs that hit the documented edge cases, mixed with ordinary random values.
uint32_t pick_word(ir::ScalarType t, std::mt19937& rng) {
  static const float kFloats[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -2.5f, 3.75f, 1e-40f, 1e30f, -1e30f,
                                  std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                  std::numeric_limits<float>::quiet_NaN(), 100.0f, 0.1f, 7.0f, 2.0f, -0.75f};
  static const int32_t kInts[] = {0, 1, -1, 2, -2, 3, 7, 31, 32, 33, -7, INT32_MIN, INT32_MAX, 5, -33};
  static const uint32_t kUints[] = {0u, 1u, 2u, 3u, 31u, 32u, 33u, 0xffffffffu, 0x80000000u, 9u, 40u};
  bool edge = rng() % 2 == 0;
  switch (t) {
    case ir::ScalarType::kFloat:
      if (edge) return std::bit_cast<uint32_t>(kFloats[rng() % std::size(kFloats)]);
      return std::bit_cast<uint32_t>(std::uniform_real_distribution<float>(-10.0f, 10.0f)(rng));
    case ir::ScalarType::kInt:
      if (edge) return uint32_t(kInts[rng() % std::size(kInts)]);
      return uint32_t(std::uniform_int_distribution<int32_t>(-50, 50)(rng));
    case ir::ScalarType::kUint:
      if (edge) return kUints[rng() % std::size(kUints)];
      return std::uniform_int_distribution<uint32_t>(0, 100)(rng);
    case ir::ScalarType::kBool: return rng() % 2;
  }
  return 0;
}

std::string hex(uint32_t w) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", w);
  return b;
}

/// Runs every function of `shader` on both engines; returns the number of functions compared.
int compare_shader(const std::string& shader, const std::vector<EntryRef>& entries,
                   const std::vector<std::string>& skip = {},
                   ir::PrecisionPolicy precision = ir::PrecisionPolicy::kFp32) {
  std::string text = read_shader(shader);
  frontend::CompileOptions options;
  options.precision = precision;
  frontend::FunctionsResult r = frontend::lower_functions({text, shader}, ir::Stage::kFragment, options);
  EXPECT_TRUE(r.ok) << shader;
  for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.str();
  int compared = 0;
  std::mt19937 rng(12345);
  for (const ir::FunctionModule& f : r.functions) {
    if (std::find(skip.begin(), skip.end(), f.name) != skip.end()) continue;
    EXPECT_EQ(f.cannot_generate, "") << f.name;
    const EntryRef* entry = nullptr;
    for (const EntryRef& e : entries)
      if (f.mangled == e.signature) entry = &e;
    if (!entry) {
      ADD_FAILURE() << shader << ": no emitted entry for " << f.mangled;
      continue;
    }
    interp::CompiledStage stage = interp::compile_stage(f.module);
    std::unique_ptr<interp::StageExecutor> executor = interp::make_executor(stage, interp::Budget{});  // fp64: 64-bit words
    interp::StageExecutor& ex = *executor;
    std::vector<const ir::InterfaceVar*> uniforms = codegen::header::entry_uniforms(f);
    int mismatches = 0;
    for (int batch = 0; batch < 8 && mismatches < 5; ++batch) {
      std::vector<uint32_t> uniform_words;
      for (const ir::InterfaceVar* u : uniforms) {
        std::vector<uint32_t> words;
        for (uint32_t k = 0; k < u->type.slot_count(); ++k) words.push_back(pick_word(u->type.slot_scalar(k), rng));
        ex.set_uniform_words(u->first, words);
        uniform_words.insert(uniform_words.end(), words.begin(), words.end());
      }
      std::vector<std::vector<uint32_t>> lane_inputs(interp::kLanes);
      for (int l = 0; l < interp::kLanes; ++l)
        for (const ir::InterfaceVar& in : f.module.inputs)
          for (uint32_t k = 0; k < in.type.slot_count(); ++k) {
            uint32_t w = pick_word(in.type.slot_scalar(k), rng);
            ex.reg(in.first + k)[l] = w;
            lane_inputs[size_t(l)].push_back(w);
          }
      ex.run(~0ull);
      for (int l = 0; l < interp::kLanes && mismatches < 5; ++l) {
        std::vector<uint32_t> expected;
        std::vector<bool> is_float;
        for (const ir::InterfaceVar& o : f.module.outputs)
          for (uint32_t k = 0; k < o.type.slot_count(); ++k) {
            expected.push_back(ex.reg(o.first + k)[l]);
            is_float.push_back(o.type.slot_scalar(k) == ir::ScalarType::kFloat);
          }
        std::vector<uint32_t> got(expected.size() + 1, 0xdeadbeefu);
        entry->call(lane_inputs[size_t(l)].data(), got.data(), uniform_words.data());
        for (size_t w = 0; w < expected.size(); ++w) {
          if (got[w] == expected[w]) continue;
          // IEEE 754 leaves which NaN an op returns (sign, payload) to the operand order,
          // which each compiler picks for commutative ops: any NaN matches any NaN.
          if (is_float[w] && std::isnan(std::bit_cast<float>(got[w])) && std::isnan(std::bit_cast<float>(expected[w])))
            continue;
          std::string inputs;
          for (uint32_t v : lane_inputs[size_t(l)]) inputs += " " + hex(v);
          ADD_FAILURE() << shader << ": " << f.name << " output word " << w << ": C++ " << hex(got[w])
                        << ", interpreter " << hex(expected[w]) << "; inputs" << inputs;
          ++mismatches;
          break;
        }
        EXPECT_EQ(got.back(), 0xdeadbeefu) << f.name << " wrote past its outputs";
      }
    }
    ++compared;
  }
  return compared;
}

TEST(HeaderDiff, FloatOpsMatchTheInterpreterBitForBit) {
  EXPECT_EQ(compare_shader("float_ops.frag", entries_of(gen_float_ops::entries::kAll)), 10);
}

TEST(HeaderDiff, IntOpsMatchTheInterpreterBitForBit) {
  EXPECT_EQ(compare_shader("int_ops.frag", entries_of(gen_int_ops::entries::kAll)), 14);
}

TEST(HeaderDiff, ControlFlowMatchesTheInterpreterBitForBit) {
  EXPECT_EQ(compare_shader("control.frag", entries_of(gen_control::entries::kAll), {"endless"}), 11);
}

TEST(HeaderDiff, PrecisionPoliciesMatchTheInterpreterBitForBit) {
  // The same IR rewrite feeds both, so the emitted rounding calls give the interpreter's bits.
  EXPECT_EQ(compare_shader("mediump_ops.frag", entries_of(gen_mediump_fp16::entries::kAll), {},
                           ir::PrecisionPolicy::kFp16),
            8);
  EXPECT_EQ(compare_shader("mediump_ops.frag", entries_of(gen_mediump_es_min::entries::kAll), {},
                           ir::PrecisionPolicy::kEsMin),
            8);
}

TEST(HeaderDiff, Fp64MatchesTheInterpreterBitForBit) {
  // Headers emitted with --precision fp64 compute in double (libm's binary64 functions
  // included) and round once at their binary32 results, as Executor<Fp64Policy> does.
  EXPECT_EQ(compare_shader("float_ops.frag", entries_of(gen_float_ops_fp64::entries::kAll), {}, ir::PrecisionPolicy::kFp64), 10);
  EXPECT_EQ(compare_shader("int_ops.frag", entries_of(gen_int_ops_fp64::entries::kAll), {}, ir::PrecisionPolicy::kFp64), 14);
  EXPECT_EQ(compare_shader("control.frag", entries_of(gen_control_fp64::entries::kAll), {"endless"}, ir::PrecisionPolicy::kFp64),
            11);
  EXPECT_EQ(compare_shader("data.frag", entries_of(gen_data_fp64::entries::kAll), {}, ir::PrecisionPolicy::kFp64), 12);
}

TEST(HeaderDiff, AggregatesMatchTheInterpreterBitForBit) {
  EXPECT_EQ(compare_shader("data.frag", entries_of(gen_data::entries::kAll)), 12);
}

}  // namespace
}  // namespace fragcheck
