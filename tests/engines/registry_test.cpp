// The one engine registry: every row can be made and is what it says, names are checked against
// it (an unknown name lists the known ones), the default set and the evaluators come from it,
// and run_engines shares the interpreter's capture and says why an engine does not apply.
#include "engines/registry.h"

#include <gtest/gtest.h>

#include <set>

#include "engines/run_engines.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

namespace fragcheck::engines {
namespace {

TEST(EngineRegistry, EveryRowMakesTheEngineItNames) {
  std::set<std::string> names;
  for (const EngineInfo& info : all_engines()) {
    EXPECT_TRUE(names.insert(info.name).second) << "two rows named " << info.name;
    EXPECT_FALSE(info.summary.empty()) << info.name;
    std::string error;
    std::unique_ptr<Engine> e = make_engine(info.name, {}, &error);
    ASSERT_NE(e, nullptr) << info.name << ": " << error;
    EXPECT_EQ(e->name(), info.name);
    EXPECT_EQ(e->info().kind, info.kind);
    EXPECT_EQ(find_engine(info.name), &info);
  }
  for (const char* expected : {"interp", "cpp", "mesa-llvmpipe", "mesa-llvmpipe-exact", "mesa-softpipe", "phong",
                               "phong-raycast", "texture-reference"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
}

TEST(EngineRegistry, AnUnknownNameIsAnErrorListingTheKnownOnes) {
  std::string error;
  EXPECT_EQ(make_engine("mesa-llvmpipe-fast", {}, &error), nullptr);
  EXPECT_NE(error.find("unknown engine 'mesa-llvmpipe-fast'"), std::string::npos) << error;
  EXPECT_NE(error.find("known: " + engine_list()), std::string::npos) << error;
  EXPECT_FALSE(check_engine_name("phong-raycst", {}, &error));
  EXPECT_TRUE(check_engine_name("phong-raycast", {}, &error));
  EXPECT_EQ(find_engine("nope"), nullptr);
}

TEST(EngineRegistry, EvaluatorsAreTheInterpreterAndTheCppEngine) {
  EXPECT_EQ(engine_names(is_evaluator), (std::vector<std::string>{"interp", "cpp"}));
  const interp::KernelProvider* kernels = reinterpret_cast<const interp::KernelProvider*>(1);
  std::string error;
  ASSERT_TRUE(evaluator_kernels("interp", &kernels, &error)) << error;
  EXPECT_EQ(kernels, nullptr);  // interpreted
  ASSERT_TRUE(evaluator_kernels("cpp", &kernels, &error)) << error;
  EXPECT_NE(kernels, nullptr);
  EXPECT_FALSE(evaluator_kernels("mesa-softpipe", &kernels, &error));
  EXPECT_NE(error.find("known: interp, cpp"), std::string::npos) << error;
}

TEST(EngineRegistry, TheDefaultSetIsEverythingButTheCppEngine) {
  for (const EngineInfo& info : all_engines()) EXPECT_EQ(info.in_default_set, info.name != "cpp") << info.name;
}

struct LoadedScene {
  scene::Scene scene;
  scene::PreparedScene prepared;
};

void load(const std::string& example, LoadedScene* out) {
  Diagnostics d;
  const std::string path = std::string(FRAGCHECK_SOURCE_DIR) + "/examples/" + example + "/scene.json";
  ASSERT_TRUE(scene::load_scene(path, &out->scene, &d)) << format_diagnostics(d);
  ASSERT_TRUE(scene::prepare_scene(out->scene, &out->prepared, &d)) << format_diagnostics(d);
}

TEST(RunEngines, OraclesGetTheInterpretersInputsWithoutTheInterpreterAsked) {
  LoadedScene s;
  load("phong", &s);
  std::string error;
  std::unique_ptr<Engine> phong = make_engine("phong", {}, &error);
  EngineInput in{s.scene, s.prepared, 1};
  std::vector<EngineRun> runs = run_engines({phong.get()}, in);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].ok) << runs[0].error;
  EXPECT_EQ(runs[0].name, "phong");
  // Without run_engines' capture the engine reports what it lacks instead of drawing.
  EngineRun bare = phong->run(in);
  EXPECT_FALSE(bare.ok);
  EXPECT_NE(bare.error.find("no inputs"), std::string::npos) << bare.error;
}

TEST(RunEngines, AnEngineThatDoesNotApplySaysWhy) {
  LoadedScene s;
  load("gouraud", &s);  // the fragment shader reads no position or normal
  std::string error;
  std::unique_ptr<Engine> phong = make_engine("phong", {}, &error);
  std::unique_ptr<Engine> reference = make_engine("texture-reference", {}, &error);
  std::unique_ptr<Engine> interp = make_engine("interp", {}, &error);
  EngineInput in{s.scene, s.prepared, 1};
  std::string why;
  EXPECT_FALSE(phong->applies(in, &why));
  EXPECT_NE(why.find("does not read"), std::string::npos) << why;
  std::vector<EngineRun> runs = run_engines({interp.get(), phong.get(), reference.get()}, in);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_TRUE(runs[0].ok) << runs[0].error;
  EXPECT_FALSE(runs[1].ok);
  EXPECT_EQ(runs[1].error, why);
  EXPECT_FALSE(runs[2].ok);
  EXPECT_NE(runs[2].error.find("texture case"), std::string::npos) << runs[2].error;
}

}  // namespace
}  // namespace fragcheck::engines
