// The persistent Mesa worker: one process serves a renderer's renders one after another, gives
// the same images as a fresh process per render (no state leaks from one request to the next),
// is replaced after each kind of failure, and reports its start-up only where it happened.
#include <dirent.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "reference/mesa/child_process.h"
#include "reference/mesa/osmesa_renderer.h"
#include "reference/mesa/protocol.h"

namespace fragcheck::reference {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Driver = OsmesaOptions::Driver;

constexpr uint32_t kNearest = 0x2600;

// Process ids of this process's children, found through /proc without reaping anything.
std::vector<int> child_pids() {
  std::vector<int> pids;
  const std::string self = std::to_string(::getpid());
  DIR* proc = ::opendir("/proc");
  if (!proc) return pids;
  while (const dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream stat(std::string("/proc/") + e->d_name + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 &&
        std::to_string(ppid) == self) {
      pids.push_back(std::stoi(e->d_name));
    }
  }
  ::closedir(proc);
  return pids;
}

// The children started since `before` was taken: workers of renderers that other tests in this
// process keep (static ones) are not counted.
std::vector<int> new_children(const std::vector<int>& before) {
  std::vector<int> added;
  for (int pid : child_pids()) {
    if (std::find(before.begin(), before.end(), pid) == before.end()) added.push_back(pid);
  }
  return added;
}

OsmesaOptions options_for(Driver driver) {
  OsmesaOptions options;
  options.driver = driver;
  options.worker_path = FRAGCHECK_MESA_WORKER;
  return options;
}

const std::vector<float> kQuad = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};

GlRenderRequest request_with(const std::string& fs) {
  GlRenderRequest r;
  r.vertex_source = R"(
attribute vec2 pos;
varying vec2 uv;
void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  r.fragment_source = fs;
  r.width = r.height = 8;
  r.vertex_count = 6;
  r.attributes.push_back({"pos", 2, kQuad});
  return r;
}

// Requests that each change state a later one relies on being at its default: a texture on unit
// 3 then a shader that samples unit 3 with nothing bound (an incomplete texture: (0, 0, 0, 1)),
// depth test and culling on then off, attributes enabled then absent, a failing compile between.
std::vector<GlRenderRequest> varied_requests() {
  std::vector<GlRenderRequest> requests;
  const char* sample3 = R"(
precision highp float;
uniform sampler2D s;
varying vec2 uv;
void main() { gl_FragColor = texture2D(s, uv) + vec4(0.0, 0.0, 0.25, 0.0); }
)";
  GlRenderRequest textured = request_with(sample3);
  GlTexture t;
  t.unit = 3;
  t.min_filter = t.mag_filter = kNearest;
  t.levels.push_back({2, 2, {200, 0, 0, 255, 0, 200, 0, 255, 0, 0, 200, 255, 9, 9, 9, 9}});
  textured.textures.push_back(t);
  textured.uniforms = {{"s", {3}}};
  textured.depth_test = true;
  textured.cull = GlRenderRequest::Cull::kBack;
  requests.push_back(textured);

  GlRenderRequest unbound = request_with(sample3);
  unbound.uniforms = {{"s", {3}}};
  requests.push_back(unbound);

  GlRenderRequest broken = request_with("precision mediump float; void main() { oops; }");
  requests.push_back(broken);

  // A second attribute at location 1 in one request, none in the next: the next one's
  // attribute must read the default (0, 0, 0, 1), not the previous request's array.
  GlRenderRequest two_attributes = request_with(R"(
precision highp float;
varying vec4 c;
void main() { gl_FragColor = c; }
)");
  two_attributes.vertex_source = R"(
attribute vec2 pos;
attribute vec4 color;
varying vec4 c;
void main() { c = color; gl_Position = vec4(pos, 0.0, 1.0); }
)";
  two_attributes.attributes.push_back({"color", 4, std::vector<float>(24, 0.5f)});
  requests.push_back(two_attributes);
  GlRenderRequest attribute_missing = two_attributes;
  attribute_missing.attributes.pop_back();
  requests.push_back(attribute_missing);

  GlRenderRequest plain = request_with(R"(
precision highp float;
varying vec2 uv;
void main() { gl_FragColor = vec4(uv, 0.25, 1.0); }
)");
  plain.clear_color = {0.5f, 0.5f, 0.5f, 1};
  requests.push_back(plain);
  return requests;
}

void expect_same(const GlRenderResult& a, const GlRenderResult& b, size_t i) {
  EXPECT_EQ(a.ok, b.ok) << i;
  EXPECT_EQ(a.error, b.error) << i;
  EXPECT_TRUE(a.rgba8 == b.rgba8) << i;
  EXPECT_TRUE(a.rgba_float == b.rgba_float) << i;
  EXPECT_TRUE(a.covered == b.covered) << i;
}

class MesaPersistentWorkerTest : public ::testing::TestWithParam<Driver> {};

TEST_P(MesaPersistentWorkerTest, OneProcessGivesWhatFreshProcessesGive) {
  const std::vector<GlRenderRequest> requests = varied_requests();
  const std::vector<int> before = child_pids();
  const auto persistent = make_osmesa_renderer(options_for(GetParam()));
  std::vector<GlRenderResult> kept;
  std::vector<int> pids;
  for (const GlRenderRequest& r : requests) {
    kept.push_back(persistent->render(r));
    const std::vector<int> children = new_children(before);
    ASSERT_EQ(children.size(), 1u);
    pids.push_back(children[0]);
  }
  EXPECT_THAT(pids, ::testing::Each(pids[0]));  // the failed compile did not end the worker
  for (size_t i = 0; i < requests.size(); ++i) {
    const GlRenderResult fresh = make_osmesa_renderer(options_for(GetParam()))->render(requests[i]);
    expect_same(kept[i], fresh, i);
  }
  // And what they show is what the requests ask for.
  ASSERT_TRUE(kept[1].ok) << kept[1].error;
  EXPECT_EQ(kept[1].rgba8[0], 0);                 // unit 3 unbound now: (0, 0, 0.25, 1)
  EXPECT_EQ(kept[1].rgba8[2], 64);
  EXPECT_FALSE(kept[2].ok);
  EXPECT_EQ(kept[3].rgba8[0], 128);
  EXPECT_EQ(kept[4].rgba8[0], 0);                 // the missing attribute reads (0, 0, 0, 1)
  EXPECT_EQ(kept[4].rgba8[3], 255);
}

TEST_P(MesaPersistentWorkerTest, SetupCountsTheProcessStartOnlyOnce) {
  const auto renderer = make_osmesa_renderer(options_for(GetParam()));
  const GlRenderRequest request = varied_requests().back();
  const GlRenderResult first = renderer->render(request);
  const GlRenderResult second = renderer->render(request);
  ASSERT_TRUE(first.ok) << first.error;
  ASSERT_TRUE(second.ok) << second.error;
  // Process start, library loading and the context take tens of milliseconds at least; the
  // second render only makes its framebuffers.
  EXPECT_GT(first.setup_ms, 5.0);
  EXPECT_LT(second.setup_ms, first.setup_ms / 4);
  EXPECT_GE(first.total_ms, first.setup_ms);
  EXPECT_THAT(second.renderer, HasSubstr(GetParam() == Driver::kLlvmpipe ? "llvmpipe" : "softpipe"));
}

INSTANTIATE_TEST_SUITE_P(Mesa, MesaPersistentWorkerTest,
                         ::testing::Values(Driver::kLlvmpipe, Driver::kSoftpipe),
                         [](const auto& info) {
                           return info.param == Driver::kLlvmpipe ? "llvmpipe" : "softpipe";
                         });

struct FaultCase {
  const char* fault;   // fails the 2nd request of every worker process
  const char* message; // how the parent reports it
};

class MesaWorkerRecoveryTest : public ::testing::TestWithParam<FaultCase> {};

TEST_P(MesaWorkerRecoveryTest, TheNextRenderGetsANewWorker) {
  OsmesaOptions options = options_for(Driver::kLlvmpipe);
  options.extra_env = {{"FRAGCHECK_MESA_WORKER_FAULT", std::string(GetParam().fault) + ":2"}};
  options.timeout_seconds = 2;
  const std::vector<int> others = child_pids();
  const auto renderer = make_osmesa_renderer(options);
  const GlRenderRequest request = varied_requests().back();

  const GlRenderResult before = renderer->render(request);
  ASSERT_TRUE(before.ok) << before.error;
  const std::vector<int> first_worker = new_children(others);
  ASSERT_EQ(first_worker.size(), 1u);

  const GlRenderResult failed = renderer->render(request);
  ASSERT_FALSE(failed.ok);
  EXPECT_THAT(failed.error, StartsWith(std::string("mesa-llvmpipe: ") + GetParam().message));
  EXPECT_TRUE(new_children(others).empty());  // killed or exited, and reaped

  const GlRenderResult after = renderer->render(request);
  ASSERT_TRUE(after.ok) << after.error;
  const std::vector<int> second_worker = new_children(others);
  ASSERT_EQ(second_worker.size(), 1u);
  EXPECT_NE(second_worker[0], first_worker[0]);
  EXPECT_TRUE(after.rgba8 == before.rgba8);
  EXPECT_TRUE(after.rgba_float == before.rgba_float);
  EXPECT_GT(after.setup_ms, 5.0);  // a process start again
}

INSTANTIATE_TEST_SUITE_P(
    Mesa, MesaWorkerRecoveryTest,
    ::testing::Values(FaultCase{"crash", "worker killed by SIGSEGV"},
                      FaultCase{"hang", "timed out after 2.0 s"},
                      FaultCase{"garbage", "garbled result from worker:"},
                      FaultCase{"exit", "worker exited with status 7"}),
    [](const auto& info) { return std::string(info.param.fault); });

TEST(MesaWorkerConcurrencyTest, ThreadsSharingARendererTakeTurns) {
  const std::vector<int> others = child_pids();
  const auto renderer = make_osmesa_renderer(options_for(Driver::kSoftpipe));
  const GlRenderRequest request = varied_requests().back();
  const GlRenderResult reference = renderer->render(request);
  ASSERT_TRUE(reference.ok) << reference.error;
  std::vector<GlRenderResult> results(4);
  std::vector<std::thread> threads;
  for (GlRenderResult& r : results) {
    threads.emplace_back([&] { r = renderer->render(request); });
  }
  for (std::thread& t : threads) t.join();
  for (const GlRenderResult& r : results) {
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.rgba_float == reference.rgba_float);
  }
  EXPECT_EQ(new_children(others).size(), 1u);
}

TEST(MesaWorkerConcurrencyTest, DestroyingTheRendererEndsTheWorker) {
  const std::vector<int> others = child_pids();
  {
    const auto renderer = make_osmesa_renderer(options_for(Driver::kLlvmpipe));
    ASSERT_TRUE(renderer->render(varied_requests().back()).ok);
    EXPECT_EQ(new_children(others).size(), 1u);
  }
  EXPECT_TRUE(new_children(others).empty());
}

// ---------------------------------------------------------------------------------------------
// The worker's side of the stream, spoken to directly (the renderer validates before sending,
// so these requests would never reach a worker through it).

using mesa::PersistentChild;
using Status = PersistentChild::Exchange::Status;

PersistentChild::Clock::time_point in_seconds(double s) {
  return PersistentChild::Clock::now() +
         std::chrono::duration_cast<PersistentChild::Clock::duration>(
             std::chrono::duration<double>(s));
}

PersistentChild::FrameLength frames_of(uint32_t magic) {
  return [magic](std::span<const uint8_t> bytes, std::string& error) {
    return mesa::frame_length(bytes, magic, uint64_t{1} << 32, error);
  };
}

GlRenderResult answer(PersistentChild& worker, const std::vector<uint8_t>& frame) {
  const PersistentChild::Exchange ex =
      worker.exchange(frame, frames_of(mesa::kResultMagic), 64 << 20, 4096, in_seconds(30));
  GlRenderResult result;
  EXPECT_EQ(ex.status, Status::kFrame) << ex.error << ex.stderr_tail;
  if (ex.status == Status::kFrame) {
    EXPECT_EQ(mesa::decode_result(ex.output, result), "");
  }
  return result;
}

TEST(MesaWorkerStreamTest, MalformedRequestsAreAnsweredNotCrashedOn) {
  const char* env_base[] = {nullptr};
  // An ASan build of the worker reports Mesa's never-freed singletons at exit and would turn
  // the exit status checked below into 1 (the renderer sets the same option; osmesa_renderer.cpp).
  const std::vector<std::pair<std::string, std::string>> set = {{"GALLIUM_DRIVER", "softpipe"},
                                                                {"ASAN_OPTIONS", "detect_leaks=0"}};
  PersistentChild worker;
  ASSERT_EQ(worker.start(FRAGCHECK_MESA_WORKER, mesa::environment_with(env_base, set, {})), "");
  const GlRenderResult greeting = answer(worker, {});
  ASSERT_TRUE(greeting.ok) << greeting.error;
  EXPECT_THAT(greeting.renderer, HasSubstr("softpipe"));

  // Decodes, but breaks the rules: a level one byte short.
  GlRenderRequest bad = varied_requests().front();
  bad.textures[0].levels[0].data.pop_back();
  GlRenderResult r = answer(worker, mesa::encode_request(bad));
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("invalid request: texture on unit 3 (GL_TEXTURE_2D): level 0 "
                                  "has 15 bytes, expected 16"));

  // A well-framed payload that does not decode: the frame ends where its header says, so the
  // worker answers and reads on.
  std::vector<uint8_t> chopped = mesa::encode_request(varied_requests().back());
  chopped.resize(chopped.size() - 7);
  const uint64_t payload = chopped.size() - mesa::kHeaderBytes;
  for (int i = 0; i < 8; ++i) chopped[8 + i] = static_cast<uint8_t>(payload >> (8 * i));
  r = answer(worker, chopped);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("malformed request: truncated at"));

  // Still serving.
  r = answer(worker, mesa::encode_request(varied_requests().back()));
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.width, 8);

  // A header that is not one: the stream cannot be followed, so one answer and exit status 4.
  const std::vector<uint8_t> junk(16, 'x');
  r = answer(worker, junk);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.error, StartsWith("malformed request: bad magic"));
  const PersistentChild::Exchange end =
      worker.exchange({}, frames_of(mesa::kResultMagic), 1 << 20, 4096, in_seconds(30));
  EXPECT_EQ(end.status, Status::kExited);
  EXPECT_EQ(end.exit_code, 4);
  EXPECT_FALSE(worker.alive());
}

TEST(MesaWorkerStreamTest, LargeFramesBothWaysInOneProcess) {
  // cat echoes while we are still writing: the exchange must read and write together, and
  // stop at the frame's end so the next exchange starts on a frame boundary.
  GlRenderRequest big = varied_requests().front();
  big.textures[0].levels[0] = {1024, 1024, std::vector<uint8_t>(1024 * 1024 * 4, 0x5A)};
  const std::vector<uint8_t> frame = mesa::encode_request(big);
  PersistentChild cat;
  ASSERT_EQ(cat.start("/bin/cat", {}), "");
  const pid_t pid = cat.pid();
  for (int i = 0; i < 2; ++i) {
    const PersistentChild::Exchange ex = cat.exchange(
        frame, frames_of(mesa::kRequestMagic), frame.size(), 4096, in_seconds(30));
    ASSERT_EQ(ex.status, Status::kFrame) << ex.error;
    EXPECT_TRUE(ex.output == frame);
  }
  EXPECT_EQ(cat.pid(), pid);
  EXPECT_TRUE(cat.alive());
  cat.stop();
  EXPECT_FALSE(cat.alive());
}

}  // namespace
}  // namespace fragcheck::reference
