// The image comparison behind every engine's report: images with known, hand-placed
// differences, so each statistic can be checked against a value worked out by hand.
#include "compare/heatmap.h"
#include "compare/metrics.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "interp/framebuffer.h"

namespace fragcheck {
namespace {

using compare::compare_images;
using compare::CompareReport;
using compare::EngineImage;
using compare::Tolerance;
using compare::ulp_distance;

namespace fs = std::filesystem;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr uint64_t kMaxUlp = std::numeric_limits<uint64_t>::max();

EngineImage solid(int width, int height, std::array<float, 4> colour) {
  EngineImage image;
  image.width = width;
  image.height = height;
  for (int p = 0; p < width * height; ++p)
    image.rgba.insert(image.rgba.end(), colour.begin(), colour.end());
  return image;
}

float* at(EngineImage& image, int x, int y) {
  return &image.rgba[(size_t(y) * image.width + x) * 4];
}

/// The value whose UNORM8 byte is exactly k, so a difference of n in k is n steps.
float byte_value(int k) { return float(k) / 255.0f; }

TEST(CompareTest, IdenticalImagesHaveNoError) {
  EngineImage a = solid(4, 3, {0.25f, 0.5f, 0.75f, 1.0f});
  CompareReport r = compare_images(a, a, Tolerance{});
  EXPECT_EQ(r.width, 4);
  EXPECT_EQ(r.height, 3);
  EXPECT_EQ(r.compared, 12u);
  EXPECT_EQ(r.only_test, 0u);
  EXPECT_EQ(r.only_reference, 0u);
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(r.mean_abs, 0.0);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.max_rgba8_steps, 0);
  EXPECT_EQ(r.max_ulp, 0u);
  EXPECT_EQ(r.over_tolerance, 0u);
  EXPECT_EQ(r.fraction_over, 0.0);
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{12, 0, 0, 0}));
  EXPECT_TRUE(r.has_worst);
  EXPECT_EQ(r.worst.x, 0);  // nothing is worse than the first pixel
  EXPECT_EQ(r.worst.y, 0);
}

TEST(CompareTest, OneStepIsWithinDefaultTolerance) {
  EngineImage ref = solid(3, 3, {byte_value(100), byte_value(50), byte_value(0), 1.0f});
  EngineImage test = ref;
  at(test, 1, 2)[0] = byte_value(101);
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.max_rgba8_steps, 1);
  EXPECT_EQ(r.over_tolerance, 0u);
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{8, 1, 0, 0}));
  EXPECT_EQ(r.worst.x, 1);
  EXPECT_EQ(r.worst.y, 2);
  EXPECT_EQ(r.worst.test8[0], 101);
  EXPECT_EQ(r.worst.reference8[0], 100);
}

TEST(CompareTest, TwoStepsAreOverDefaultTolerance) {
  EngineImage ref = solid(2, 2, {byte_value(100), byte_value(100), byte_value(100), 1.0f});
  EngineImage test = ref;
  at(test, 0, 1)[2] = byte_value(98);
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.max_rgba8_steps, 2);
  EXPECT_EQ(r.over_tolerance, 1u);
  EXPECT_DOUBLE_EQ(r.fraction_over, 0.25);
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{3, 0, 1, 0}));
  // A looser step tolerance accepts it.
  EXPECT_EQ(compare_images(test, ref, Tolerance{.rgba8_steps = 2}).over_tolerance, 0u);
}

TEST(CompareTest, ThreeOrMoreStepsShareTheLastHistogramBin) {
  EngineImage ref = solid(3, 1, {0.0f, 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  at(test, 0, 0)[0] = byte_value(3);
  at(test, 1, 0)[1] = byte_value(200);
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{1, 0, 0, 2}));
  EXPECT_EQ(r.max_rgba8_steps, 200);
  EXPECT_EQ(r.worst_steps.x, 1);
}

TEST(CompareTest, FloatAbsToleranceCatchesErrorsBelowOneStep) {
  EngineImage ref = solid(2, 1, {0.5f, 0.5f, 0.5f, 1.0f});
  EngineImage test = ref;
  at(test, 1, 0)[1] = 0.501f;                                            // same byte as 0.5
  EXPECT_EQ(compare_images(test, ref, Tolerance{}).over_tolerance, 0u);  // abs < 0: not used
  CompareReport strict = compare_images(test, ref, Tolerance{.abs = 0.0005});
  EXPECT_EQ(strict.max_rgba8_steps, 0);
  EXPECT_EQ(strict.over_tolerance, 1u);
  EXPECT_NEAR(strict.max_abs, 0.001, 1e-7);
  EXPECT_EQ(compare_images(test, ref, Tolerance{.abs = 0.002}).over_tolerance, 0u);
  // abs = 0 demands exact floats.
  EXPECT_EQ(compare_images(test, ref, Tolerance{.abs = 0.0}).over_tolerance, 1u);
  EXPECT_EQ(compare_images(ref, ref, Tolerance{.abs = 0.0}).over_tolerance, 0u);
}

TEST(CompareTest, UlpDistanceOnAdjacentFloatsAndAcrossZero) {
  const float one_up = std::nextafter(1.0f, 2.0f);
  const float denorm = std::numeric_limits<float>::denorm_min();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(ulp_distance(1.0f, 1.0f), 0u);
  EXPECT_EQ(ulp_distance(1.0f, one_up), 1u);
  EXPECT_EQ(ulp_distance(one_up, 1.0f), 1u);
  EXPECT_EQ(ulp_distance(1.0f, std::nextafter(1.0f, 0.0f)), 1u);
  EXPECT_EQ(ulp_distance(0.0f, -0.0f), 0u);
  EXPECT_EQ(ulp_distance(denorm, 0.0f), 1u);
  EXPECT_EQ(ulp_distance(-denorm, -0.0f), 1u);
  EXPECT_EQ(ulp_distance(denorm, -denorm), 2u);
  EXPECT_EQ(ulp_distance(-1.0f, 1.0f), 2u * 0x3f800000u);
  EXPECT_EQ(ulp_distance(std::numeric_limits<float>::max(), inf), 1u);
  EXPECT_EQ(ulp_distance(kNan, 1.0f), kMaxUlp);
  EXPECT_EQ(ulp_distance(1.0f, kNan), kMaxUlp);
  EXPECT_EQ(ulp_distance(kNan, kNan), kMaxUlp);

  EngineImage ref = solid(2, 2, {1.0f, 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  at(test, 1, 1)[0] = std::nextafter(1.0f, 0.0f);
  at(test, 0, 1)[1] = -denorm;
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.max_ulp, 1u);
  EXPECT_EQ(r.over_tolerance, 0u);
}

// Two pixels, eight channels. Raw errors: 0.5 (1.5 against 1.0, unclamped) and 0.25; the
// clamped values differ only in the 0.25.
//   mean_abs = 0.75 / 8,  rmse = sqrt((0.25 + 0.0625) / 8),  psnr = 10 log10(8 / 0.0625) = 10
//   log10(128)
TEST(CompareTest, StatisticsOnHandComputedCase) {
  EngineImage ref = solid(2, 1, {0.0f, 0.0f, 0.0f, 1.0f});
  at(ref, 0, 0)[0] = 1.0f;
  EngineImage test = ref;
  at(test, 0, 0)[0] = 1.5f;
  at(test, 1, 0)[0] = 0.25f;
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.compared, 2u);
  EXPECT_DOUBLE_EQ(r.max_abs, 0.5);
  EXPECT_DOUBLE_EQ(r.mean_abs, 0.09375);
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(0.0390625));
  EXPECT_DOUBLE_EQ(r.psnr, 10.0 * std::log10(128.0));
  EXPECT_DOUBLE_EQ(r.max_rel, 0.5);  // 0.5 / 1.0; the zero reference channel has no relative error
  EXPECT_DOUBLE_EQ(r.channel_max_abs[0], 0.5);
  EXPECT_EQ(r.channel_max_abs[1], 0.0);
  // 1.5 and 1.0 both store 255, so only the second pixel is over (by steps).
  EXPECT_EQ(r.max_rgba8_steps, 64);  // 0.25 * 255 = 63.75 -> 64
  EXPECT_EQ(r.over_tolerance, 1u);
  EXPECT_EQ(r.worst.x, 0);  // the larger raw error
  EXPECT_EQ(r.worst_steps.x, 1);
}

TEST(CompareTest, CoverageDifferencesAreCountedApartAndLeftOutOfStatistics) {
  EngineImage ref = solid(4, 1, {0.2f, 0.2f, 0.2f, 1.0f});
  EngineImage test = solid(4, 1, {0.2f, 0.2f, 0.2f, 1.0f});
  at(test, 1, 0)[0] = 0.9f;  // covered in test only
  at(ref, 2, 0)[1] = 0.9f;   // covered in reference only
  at(test, 3, 0)[2] = 0.9f;  // covered in neither
  test.covered = {1, 1, 0, 0};
  ref.covered = {1, 0, 1, 0};
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.compared, 1u);
  EXPECT_EQ(r.only_test, 1u);
  EXPECT_EQ(r.only_reference, 1u);
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(r.max_rgba8_steps, 0);
  EXPECT_EQ(r.over_tolerance, 0u);
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{1, 0, 0, 0}));
  EXPECT_TRUE(std::isinf(r.psnr));

  // Empty coverage means every pixel.
  test.covered.clear();
  CompareReport all_test = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(all_test.compared, 2u);
  EXPECT_EQ(all_test.only_test, 2u);
  EXPECT_EQ(all_test.only_reference, 0u);
}

TEST(CompareTest, NothingCoveredInBothLeavesEmptyStatistics) {
  EngineImage a = solid(2, 1, {0.0f, 0.0f, 0.0f, 0.0f});
  a.covered = {0, 0};
  CompareReport r = compare_images(a, a, Tolerance{});
  EXPECT_EQ(r.compared, 0u);
  EXPECT_FALSE(r.has_worst);
  EXPECT_EQ(r.fraction_over, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_TRUE(compare::to_json(r)["worst"].is_null());
}

TEST(CompareTest, ThreeChannelsIgnoreAlpha) {
  EngineImage ref = solid(2, 2, {0.3f, 0.3f, 0.3f, 1.0f});
  EngineImage test = ref;
  at(test, 1, 0)[3] = 0.5f;
  CompareReport rgb = compare_images(test, ref, Tolerance{.channels = 3});
  EXPECT_EQ(rgb.max_abs, 0.0);
  EXPECT_EQ(rgb.max_rgba8_steps, 0);
  EXPECT_EQ(rgb.over_tolerance, 0u);
  EXPECT_TRUE(std::isinf(rgb.psnr));
  EXPECT_EQ(rgb.worst.test[3], 1.0f);  // values are still reported whole (first pixel here)
  CompareReport rgba = compare_images(test, ref, Tolerance{});
  EXPECT_DOUBLE_EQ(rgba.max_abs, 0.5);
  EXPECT_EQ(rgba.over_tolerance, 1u);
  EXPECT_EQ(rgba.worst.x, 1);
  EXPECT_EQ(rgba.worst.test[3], 0.5f);
}

TEST(CompareTest, NanIsOverToleranceWithInfiniteMaxAbs) {
  EngineImage ref = solid(3, 1, {0.5f, 0.5f, 0.5f, 1.0f});
  EngineImage test = ref;
  at(test, 0, 0)[1] = 0.75f;  // finite error 0.25
  at(test, 2, 0)[0] = kNan;
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_TRUE(std::isinf(r.max_abs));
  EXPECT_EQ(r.nan_channels, 1u);
  EXPECT_EQ(r.max_ulp, kMaxUlp);
  EXPECT_EQ(r.over_tolerance, 2u);
  EXPECT_TRUE(std::isinf(r.channel_max_abs[0]));
  // mean and RMSE stay finite over the 11 channels that have an error value.
  EXPECT_DOUBLE_EQ(r.mean_abs, 0.25 / 11);
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(0.0625 / 11));
  // PSNR sees the NaN as the 0 a framebuffer stores: errors 0.25 and 0.5 over 12 channels.
  EXPECT_DOUBLE_EQ(r.psnr, 10.0 * std::log10(12.0 / (0.0625 + 0.25)));
  EXPECT_EQ(r.worst.x, 2);
  EXPECT_TRUE(std::isnan(r.worst.test[0]));

  nlohmann::json j = compare::to_json(r);
  EXPECT_EQ(j["max_abs"], "inf");
  EXPECT_EQ(j["worst"]["test"][0], "nan");
  EXPECT_EQ(j["nan_channels"], 1);
  EXPECT_NO_THROW((void)j.dump());

  // NaN on both sides is not a match: nothing says the engine got it for the right reason.
  EngineImage both = ref;
  at(both, 2, 0)[0] = kNan;
  CompareReport nn = compare_images(both, test, Tolerance{.channels = 1});
  EXPECT_EQ(nn.over_tolerance, 1u);
  EXPECT_EQ(nn.nan_channels, 1u);
}

TEST(CompareTest, InfinitiesAreOrdinaryValues) {
  const float inf = std::numeric_limits<float>::infinity();
  EngineImage ref = solid(2, 1, {inf, 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  CompareReport same = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(same.max_abs, 0.0);
  EXPECT_EQ(same.nan_channels, 0u);
  at(test, 1, 0)[0] = 2.0f;
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_TRUE(std::isinf(r.max_abs));
  EXPECT_TRUE(std::isinf(r.max_rel));
  EXPECT_EQ(r.max_rgba8_steps, 0);  // both clamp to 255
}

TEST(CompareTest, WorstPixelCoordinatesAndValues) {
  EngineImage ref = solid(4, 3, {0.5f, 0.5f, 0.5f, 1.0f});
  at(ref, 3, 0)[0] = 1.0f;
  EngineImage test = ref;
  at(test, 3, 0)[0] = 3.5f;  // largest float error (2.5), but both store 255: 0 steps
  at(test, 2, 1)[1] = 0.2f;  // 0.3 error, 128 - 51 = 77 steps
  at(test, 1, 2)[2] = 0.8f;  // 0.3 error, 204 - 128 = 76 steps
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.worst.x, 3);
  EXPECT_EQ(r.worst.y, 0);
  EXPECT_EQ(r.worst.test, (std::array<float, 4>{3.5f, 0.5f, 0.5f, 1.0f}));
  EXPECT_EQ(r.worst.reference, (std::array<float, 4>{1.0f, 0.5f, 0.5f, 1.0f}));
  EXPECT_EQ(r.worst.test8, (std::array<uint8_t, 4>{255, 128, 128, 255}));
  EXPECT_EQ(r.worst.reference8, (std::array<uint8_t, 4>{255, 128, 128, 255}));
  EXPECT_DOUBLE_EQ(r.max_abs, 2.5);

  ASSERT_EQ(interp::to_unorm8(0.2f), 51);
  ASSERT_EQ(interp::to_unorm8(0.8f), 204);
  EXPECT_EQ(r.max_rgba8_steps, 77);
  EXPECT_EQ(r.worst_steps.x, 2);
  EXPECT_EQ(r.worst_steps.y, 1);
  EXPECT_EQ(r.worst_steps.test8[1], 51);
}

TEST(CompareTest, WorstTiesGoToFirstPixelInRowOrder) {
  EngineImage ref = solid(3, 3, {0.0f, 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  at(test, 0, 2)[0] = 0.5f;  // a later row (storage order is bottom row first)
  at(test, 2, 1)[0] = 0.5f;  // the same row, further right
  at(test, 1, 1)[1] = 0.5f;  // first in storage order: this one
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.worst.x, 1);
  EXPECT_EQ(r.worst.y, 1);
  EXPECT_EQ(r.worst_steps.x, 1);
  EXPECT_EQ(r.worst_steps.y, 1);
}

TEST(CompareTest, Rgba8DerivedFromFloatsOrTakenAsProvided) {
  EngineImage ref = solid(2, 1, {0.5f, 0.25f, 1.5f, -1.0f});
  CompareReport derived = compare_images(ref, ref, Tolerance{});
  EXPECT_EQ(derived.worst.test8,
            (std::array<uint8_t, 4>{interp::to_unorm8(0.5f), interp::to_unorm8(0.25f), 255, 0}));

  // An engine whose own conversion truncated: identical floats, its bytes one and two below.
  EngineImage test = ref;
  test.rgba8 = {127, 63, 255, 0, 127, 62, 255, 0};
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_EQ(r.max_abs, 0.0);
  EXPECT_EQ(r.max_rgba8_steps, 2);
  EXPECT_EQ(r.steps_histogram, (std::array<uint64_t, 4>{0, 1, 1, 0}));
  EXPECT_EQ(r.over_tolerance, 1u);
  EXPECT_EQ(r.worst_steps.x, 1);
  EXPECT_EQ(r.worst_steps.test8[1], 62);

  // Only bytes (a UNORM8 readback): floats are k/255.
  EngineImage bytes_only;
  bytes_only.width = 2;
  bytes_only.height = 1;
  bytes_only.rgba8 = {128, 64, 255, 0, 128, 64, 255, 0};
  CompareReport b = compare_images(bytes_only, ref, Tolerance{.channels = 2});
  EXPECT_EQ(b.max_rgba8_steps, 0);
  EXPECT_FLOAT_EQ(b.worst.test[0], 128.0f / 255.0f);
  EXPECT_NEAR(b.max_abs, std::max(128.0 / 255 - 0.5, 64.0 / 255 - 0.25), 1e-7);
}

TEST(CompareTest, ExactDoubleFlagsAreCarriedIntoTheReport) {
  EngineImage test = solid(1, 1, {0.0f, 0.0f, 0.0f, 1.0f}), ref = test;
  ref.exact_double = true;
  CompareReport r = compare_images(test, ref, Tolerance{});
  EXPECT_FALSE(r.test_exact_double);
  EXPECT_TRUE(r.reference_exact_double);
  EXPECT_EQ(compare::to_json(r)["reference_exact_double"], true);
}

TEST(CompareTest, SizeMismatchThrowsNamingBothSizes) {
  EngineImage a = solid(2, 2, {0, 0, 0, 1}), b = solid(3, 2, {0, 0, 0, 1});
  try {
    compare_images(a, b, Tolerance{});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2x2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3x2"), std::string::npos) << e.what();
  }
}

TEST(CompareTest, MalformedInputThrows) {
  EngineImage good = solid(2, 2, {0, 0, 0, 1});
  EngineImage short_rgba = good;
  short_rgba.rgba.pop_back();
  EXPECT_THROW(compare_images(short_rgba, good, Tolerance{}), std::invalid_argument);
  EngineImage bad_coverage = good;
  bad_coverage.covered = {1, 1, 1};
  EXPECT_THROW(compare_images(good, bad_coverage, Tolerance{}), std::invalid_argument);
  EngineImage no_values = good;
  no_values.rgba.clear();
  EXPECT_THROW(compare_images(good, no_values, Tolerance{}), std::invalid_argument);
  EXPECT_THROW(compare_images(good, good, Tolerance{.channels = 5}), std::invalid_argument);
  EXPECT_THROW(compare_images(good, good, Tolerance{.channels = 0}), std::invalid_argument);
  EXPECT_THROW(compare_images(good, good, Tolerance{.rgba8_steps = -1}), std::invalid_argument);
}

TEST(CompareTest, JsonHasEveryStatisticAndSummaryReadsThem) {
  EngineImage ref = solid(2, 1, {byte_value(10), 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  at(test, 1, 0)[0] = byte_value(13);
  test.covered = {1, 1};
  ref.covered = {1, 1};
  CompareReport r = compare_images(test, ref, Tolerance{});
  nlohmann::json j = compare::to_json(r);
  for (const char* key :
       {"width",          "height",          "tolerance",       "compared", "only_test",
        "only_reference", "max_abs",         "mean_abs",        "rmse",     "psnr",
        "max_rel",        "channel_max_abs", "max_rgba8_steps", "max_ulp",  "nan_channels",
        "over_tolerance", "fraction_over",   "steps_histogram", "worst",    "worst_steps"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["max_rgba8_steps"], 3);
  EXPECT_EQ(j["worst"]["x"], 1);
  EXPECT_EQ(j["worst"]["test8"][0], 13);
  EXPECT_TRUE(j["tolerance"]["abs"].is_null());
  EXPECT_EQ(j["steps_histogram"], nlohmann::json::parse("[1,0,0,1]"));
  EXPECT_EQ(compare::to_json(compare_images(ref, ref, Tolerance{}))["psnr"], "inf");

  const std::string line = compare::summary_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("2x1"), std::string::npos) << line;
  EXPECT_NE(line.find("1 over tolerance"), std::string::npos) << line;
  EXPECT_NE(line.find("max 3 steps"), std::string::npos) << line;
  EXPECT_NE(line.find("(1, 0 from bottom)"), std::string::npos) << line;

  test.covered = {1, 0};
  const std::string edge_line = compare::summary_line(compare_images(test, ref, Tolerance{}));
  EXPECT_NE(edge_line.find("1 reference only"), std::string::npos) << edge_line;
  EXPECT_NE(compare::summary_line(compare_images(ref, ref, Tolerance{})).find("PSNR inf"),
            std::string::npos);
}

// Files: written, read back with OpenImageIO, checked pixel by pixel at known places.

class CompareImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("fragcheck_compare_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  struct Rgb8Image {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;  // top row first, as in the file
    std::array<int, 3> at_file(int x, int row) const {
      const uint8_t* p = &pixels[(size_t(row) * width + x) * channels];
      return {p[0], p[1], p[2]};
    }
  };
  static Rgb8Image read(const std::string& file) {
    Rgb8Image image;
    auto in = OIIO::ImageInput::open(file);
    if (!in) {
      ADD_FAILURE() << "cannot open " << file << ": " << OIIO::geterror();
      return image;
    }
    image.width = in->spec().width;
    image.height = in->spec().height;
    image.channels = in->spec().nchannels;
    image.pixels.resize(size_t(image.width) * image.height * image.channels);
    EXPECT_TRUE(
        in->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::UINT8, image.pixels.data()));
    return image;
  }

  fs::path dir_;
};

TEST_F(CompareImageFiles, HeatmapColoursEachKindOfPixel) {
  // 4x2, stored bottom row first. Bottom row: 0, 1, 2, 20 steps; top row: only test, only
  // reference, neither, NaN.
  EngineImage ref = solid(4, 2, {byte_value(100), byte_value(100), byte_value(100), 1.0f});
  EngineImage test = ref;
  at(test, 1, 0)[0] = byte_value(101);
  at(test, 2, 0)[1] = byte_value(102);
  at(test, 3, 0)[2] = byte_value(120);
  at(test, 3, 1)[0] = kNan;
  test.covered = {1, 1, 1, 1, 1, 0, 0, 1};
  ref.covered = {1, 1, 1, 1, 0, 1, 0, 1};
  std::string error;
  ASSERT_TRUE(compare::write_heatmap(path("heat.png"), test, ref, Tolerance{}, &error)) << error;
  Rgb8Image png = read(path("heat.png"));
  ASSERT_EQ(png.width, 4);
  ASSERT_EQ(png.height, 2);
  ASSERT_EQ(png.channels, 3);
  // File row 1 is the image's bottom row (y = 0).
  EXPECT_EQ(png.at_file(0, 1), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(png.at_file(1, 1), (std::array<int, 3>{0, 0, 160}));
  EXPECT_EQ(png.at_file(2, 1), (std::array<int, 3>{230, 210, 0}));
  EXPECT_EQ(png.at_file(3, 1), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(png.at_file(0, 0), (std::array<int, 3>{255, 0, 255}));
  EXPECT_EQ(png.at_file(1, 0), (std::array<int, 3>{255, 0, 255}));
  EXPECT_EQ(png.at_file(2, 0), (std::array<int, 3>{64, 64, 64}));
  EXPECT_EQ(png.at_file(3, 0), (std::array<int, 3>{255, 255, 255}));
}

TEST_F(CompareImageFiles, HeatmapRedBrightensFromThreeToSixteenSteps) {
  EngineImage ref = solid(3, 1, {0.0f, 0.0f, 0.0f, 1.0f});
  EngineImage test = ref;
  at(test, 0, 0)[0] = byte_value(3);
  at(test, 1, 0)[0] = byte_value(9);
  at(test, 2, 0)[0] = byte_value(16);
  std::string error;
  ASSERT_TRUE(compare::write_heatmap(path("red.png"), test, ref, Tolerance{}, &error)) << error;
  Rgb8Image png = read(path("red.png"));
  ASSERT_EQ(png.width, 3);
  const int r3 = png.at_file(0, 0)[0], r9 = png.at_file(1, 0)[0], r16 = png.at_file(2, 0)[0];
  EXPECT_LT(r3, r9);
  EXPECT_LT(r9, r16);
  EXPECT_EQ(r16, 255);
  EXPECT_EQ(png.at_file(0, 0)[1], 0);
}

TEST_F(CompareImageFiles, SideBySideIsTestReferenceHeatmapTopRowFirst) {
  EngineImage ref = solid(2, 3, {0.0f, 0.0f, 1.0f, 1.0f});
  EngineImage test = ref;
  float* bottom_left = at(test, 0, 0);
  bottom_left[0] = 1.0f;
  bottom_left[2] = 0.0f;
  float* top_right = at(ref, 1, 2);
  top_right[1] = 1.0f;
  std::string error;
  ASSERT_TRUE(compare::write_side_by_side(path("sbs.png"), test, ref, Tolerance{}, &error))
      << error;
  Rgb8Image png = read(path("sbs.png"));
  ASSERT_EQ(png.width, 6);
  ASSERT_EQ(png.height, 3);
  EXPECT_EQ(png.at_file(0, 2), (std::array<int, 3>{255, 0, 0}));    // test, bottom left
  EXPECT_EQ(png.at_file(1, 0), (std::array<int, 3>{0, 0, 255}));    // test, top right
  EXPECT_EQ(png.at_file(2, 2), (std::array<int, 3>{0, 0, 255}));    // reference, bottom left
  EXPECT_EQ(png.at_file(3, 0), (std::array<int, 3>{0, 255, 255}));  // reference, top right
  EXPECT_EQ(png.at_file(4, 2), (std::array<int, 3>{255, 0, 0}));    // heat map: 255 steps
  EXPECT_EQ(png.at_file(5, 0), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(png.at_file(4, 0), (std::array<int, 3>{0, 0, 0}));  // identical
}

TEST_F(CompareImageFiles, BadInputOrPathFailsWithMessage) {
  EngineImage a = solid(2, 2, {0, 0, 0, 1}), b = solid(2, 1, {0, 0, 0, 1});
  std::string error;
  EXPECT_FALSE(compare::write_heatmap(path("mismatch.png"), a, b, Tolerance{}, &error));
  EXPECT_NE(error.find("2x1"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(compare::write_side_by_side(path("no/such/dir/sbs.png"), a, a, Tolerance{}, &error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EngineImage empty;
  EXPECT_FALSE(compare::write_heatmap(path("empty.png"), empty, empty, Tolerance{}, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace fragcheck
