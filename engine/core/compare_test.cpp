#include "core/compare.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/json_reader.h"

namespace texmap {
namespace {

// A linear value whose sRGB encoding is exactly `byte`/255.
float fromByte(int byte) {
    return float(srgbToLinear(byte / 255.0));
}

Frame flat(int w, int h, glm::vec4 colour) {
    Frame f(w, h);
    for (glm::vec4& p : f.rgba) p = colour;
    return f;
}

// Two colours split at column `edge` (x < edge: left), with region ids 1 | 2 when `ids`.
Frame edgeFrame(int w, int h, int edge, glm::vec4 left, glm::vec4 right, bool ids) {
    Frame f(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) f.at(x, y) = x < edge ? left : right;
    if (ids) {
        f.region.resize(f.rgba.size());
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) f.region[size_t(y) * w + x] = x < edge ? 1 : 2;
    }
    return f;
}

const glm::vec4 kLeft(fromByte(200), fromByte(40), fromByte(40), 1);
const glm::vec4 kRight(fromByte(30), fromByte(60), fromByte(220), 1);

TEST(CompareFrames, IdenticalFramesAreExact) {
    Frame a = edgeFrame(8, 4, 4, kLeft, kRight, true);
    auto s = compareFrames(a, a, CompareOptions{});
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->width, 8);
    EXPECT_EQ(s->height, 4);
    EXPECT_EQ(s->maxAbs, 0.0);
    EXPECT_EQ(s->rmse, 0.0);
    EXPECT_TRUE(std::isinf(s->psnr) && s->psnr > 0);
    EXPECT_EQ(s->overThreshold, 0u);
    EXPECT_EQ(s->failing, 0u);
    EXPECT_EQ(s->discontinuityPixels, 8u);  // columns 3 and 4
}

TEST(CompareFrames, SinglePixelOffByThreeSteps) {
    Frame expected = flat(5, 5, glm::vec4(fromByte(100), fromByte(100), fromByte(100), 1));
    Frame actual = expected;
    actual.at(2, 3).g = fromByte(103);
    auto s = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->maxAbs, 3.0 / 255.0, 1e-6);
    EXPECT_EQ(s->overThreshold, 1u);
    EXPECT_EQ(s->failing, 1u);
    EXPECT_EQ(s->worstX, 2);
    EXPECT_EQ(s->worstY, 3);
    EXPECT_NEAR(s->rmse, std::sqrt((3.0 / 255.0) * (3.0 / 255.0) / 75.0), 1e-9);
    EXPECT_NEAR(s->psnr, 20.0 * std::log10(1.0 / s->rmse), 1e-9);

    CompareOptions loose;
    loose.threshold = 4.0 / 255.0;
    auto t = compareFrames(actual, expected, loose);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->overThreshold, 0u);
    EXPECT_EQ(t->failing, 0u);
    EXPECT_EQ(t->worstX, 2);  // largest difference overall when nothing fails
    EXPECT_EQ(t->worstY, 3);
}

TEST(CompareFrames, EitherSideRuleAcceptsShiftedEdge) {
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = edgeFrame(8, 4, 5, kLeft, kRight, false);  // edge one column to the right
    auto with = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(with);
    EXPECT_EQ(with->overThreshold, 4u);
    EXPECT_EQ(with->acceptedAtDiscontinuity, 4u);
    EXPECT_EQ(with->failing, 0u);

    CompareOptions off;
    off.acceptDiscontinuities = false;
    auto without = compareFrames(actual, expected, off);
    ASSERT_TRUE(without);
    EXPECT_EQ(without->failing, 4u);
    EXPECT_EQ(without->acceptedAtDiscontinuity, 0u);
    EXPECT_EQ(without->worstX, 4);

    // Without region ids in expected the rule cannot apply.
    Frame noIds = edgeFrame(8, 4, 4, kLeft, kRight, false);
    auto plain = compareFrames(actual, noIds, CompareOptions{});
    ASSERT_TRUE(plain);
    EXPECT_EQ(plain->failing, 4u);
    EXPECT_EQ(plain->discontinuityPixels, 0u);
}

TEST(CompareFrames, WrongColourAtEdgeStillFails) {
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = expected;
    actual.at(4, 1) = glm::vec4(fromByte(120), fromByte(200), fromByte(0), 1);  // neither side
    auto s = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->overThreshold, 1u);
    EXPECT_EQ(s->acceptedAtDiscontinuity, 0u);
    EXPECT_EQ(s->failing, 1u);
    EXPECT_EQ(s->worstX, 4);
    EXPECT_EQ(s->worstY, 1);
}

TEST(CompareFrames, RuleDoesNotApplyAwayFromEdges) {
    // The actual pixel matches a colour that exists two columns away, but not in its own 3x3
    // neighbourhood, so it fails.
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = expected;
    actual.at(1, 1) = kRight;
    auto s = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->failing, 1u);
}

TEST(CompareFrames, MixedRegionMakesADiscontinuity) {
    Frame expected = flat(3, 3, kLeft);
    expected.region.assign(9, 5);
    expected.region[4] = kMixedRegion;
    expected.at(0, 0) = kRight;  // a neighbour the actual centre may match
    Frame actual = expected;
    actual.at(1, 1) = kRight;
    auto s = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->discontinuityPixels, 9u);
    EXPECT_EQ(s->acceptedAtDiscontinuity, 1u);
    EXPECT_EQ(s->failing, 0u);
}

TEST(CompareFrames, SizeMismatchIsAnError) {
    auto s = compareFrames(Frame(4, 3), Frame(3, 4), CompareOptions{});
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("4x3"), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find("3x4"), std::string::npos) << s.error().message;
}

TEST(CompareFrames, NanFailsEvenAtDiscontinuities) {
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = expected;
    actual.at(4, 0).b = std::numeric_limits<float>::quiet_NaN();
    actual.at(0, 3).r = std::numeric_limits<float>::quiet_NaN();
    auto s = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->maxAbs, 1.0);
    EXPECT_EQ(s->overThreshold, 2u);
    EXPECT_EQ(s->failing, 2u);
}

TEST(CompareFrames, DiffImageColours) {
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = edgeFrame(8, 4, 5, kLeft, kRight, false);  // column 4 accepted
    actual.at(0, 0).r = fromByte(201);                        // small difference: grey
    actual.at(1, 2) = kRight;                                 // failing: red
    Frame diff;
    auto s = compareFrames(actual, expected, CompareOptions{}, &diff);
    ASSERT_TRUE(s);
    ASSERT_EQ(diff.width, 8);
    ASSERT_EQ(diff.height, 4);
    EXPECT_EQ(diff.at(7, 3), glm::vec4(0, 0, 0, 1));
    const float g = float((1.0 / 255.0) / (4.0 * 2.0 / 255.0));
    EXPECT_NEAR(diff.at(0, 0).r, g, 1e-5);
    EXPECT_NEAR(diff.at(0, 0).g, g, 1e-5);
    EXPECT_EQ(diff.at(0, 0).a, 1.0f);
    EXPECT_EQ(diff.at(1, 2), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(diff.at(4, 1), glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(s->failing, 1u);
    EXPECT_EQ(s->worstX, 1);
    EXPECT_EQ(s->worstY, 2);
}

TEST(CompareFrames, FormatStatsMentionsTheNumbers) {
    Frame expected = flat(4, 4, kLeft);
    Frame actual = expected;
    actual.at(1, 2).r = fromByte(210);
    CompareOptions options;
    auto s = compareFrames(actual, expected, options);
    ASSERT_TRUE(s);
    std::string text = formatStats(*s, options);
    EXPECT_NE(text.find("10.00/255"), std::string::npos) << text;
    EXPECT_NE(text.find("PSNR"), std::string::npos) << text;
    EXPECT_NE(text.find("1 (6.2500%)"), std::string::npos) << text;
    EXPECT_NE(text.find("(1, 2)"), std::string::npos) << text;
    EXPECT_NE(text.find("failing"), std::string::npos) << text;
}

TEST(CompareFrames, WritesComparisonImages) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("texmap_compare_test_" + std::to_string(::getpid())) / "out";
    fs::remove_all(dir.parent_path());
    Frame expected = edgeFrame(8, 4, 4, kLeft, kRight, true);
    Frame actual = edgeFrame(8, 4, 5, kLeft, kRight, false);
    Frame diff;
    ASSERT_TRUE(compareFrames(actual, expected, CompareOptions{}, &diff));
    auto written = writeComparisonImages(dir.string(), actual, expected, diff);
    ASSERT_TRUE(written) << written.error().message;
    EXPECT_EQ(*written, dir.string());
    for (const char* name :
         {"actual.png", "expected.png", "diff.png", "actual.exr", "expected.exr"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    // The reference keeps its region ids through the EXR.
    auto back = readFrame((dir / "expected.exr").string());
    ASSERT_TRUE(back);
    EXPECT_EQ(back->region, expected.region);
    fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// With bounds, a discontinuity pixel passes exactly when it lies in [lower, upper] widened by the
// threshold, and a pixel outside that interval fails even if a neighbour matches it.
TEST(CompareBounds, AcceptTheIntervalAndNothingElse) {
    Frame expected(3, 1), actual(3, 1);
    expected.region = {1, 1, 2};
    for (int x = 0; x < 3; ++x)
        expected.at(x, 0) = glm::vec4(x < 2 ? 0.2f : 0.8f, 0.2f, 0.2f, 1.0f);
    expected.lower = expected.rgba;
    expected.upper = expected.rgba;
    expected.upper[1].r = 0.8f;  // pixel 1 may show either side
    actual = expected;
    actual.lower.clear();
    actual.upper.clear();
    actual.at(1, 0).r = 0.5f;  // inside [0.2, 0.8]: legal
    CompareOptions options;
    auto inside = compareFrames(actual, expected, options);
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->failing, 0u);
    EXPECT_EQ(inside->acceptedAtDiscontinuity, 1u);
    actual.at(1, 0).r = 0.95f;  // beyond the upper bound
    auto outside = compareFrames(actual, expected, options);
    ASSERT_TRUE(outside);
    EXPECT_EQ(outside->failing, 1u);
    // Pixel 0 is a discontinuity pixel too (its neighbour has region 2... no: 0's 3x3 holds 1 and
    // 1 only), so it must match its own value: the right neighbour's colour is not accepted there.
    actual = expected;
    actual.lower.clear();
    actual.upper.clear();
    actual.at(0, 0).r = 0.8f;
    auto neighbour = compareFrames(actual, expected, options);
    ASSERT_TRUE(neighbour);
    EXPECT_EQ(neighbour->failing, 1u);
}

TEST(CompareBounds, NanBoundsAcceptNothing) {
    Frame expected(1, 1), actual(1, 1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    expected.at(0, 0) = glm::vec4(nan, nan, nan, 1.0f);
    expected.lower = expected.rgba;
    expected.upper = expected.rgba;
    expected.region = {1};
    actual.at(0, 0) = glm::vec4(1.0f);
    auto stats = compareFrames(actual, expected, CompareOptions{});
    ASSERT_TRUE(stats);
    EXPECT_EQ(stats->failing, 1u);
}

TEST(CompareBounds, SurviveTheExrRoundTrip) {
    Frame f(2, 1);
    f.rgba = {glm::vec4(0.1f, 0.2f, 0.3f, 1.0f), glm::vec4(0.4f, 0.5f, 0.6f, 1.0f)};
    f.region = {0, 7};
    f.lower = {glm::vec4(0.05f, 0.2f, 0.3f, 1.0f), f.rgba[1]};
    f.upper = {glm::vec4(0.1f, 0.9f, 0.3f, 1.0f), f.rgba[1]};
    const std::string path =
        (std::filesystem::temp_directory_path() / "texmap-bounds-test.exr").string();
    ASSERT_TRUE(writeFrame(path, f));
    auto back = readFrame(path);
    ASSERT_TRUE(back) << back.error().message;
    ASSERT_TRUE(back->hasBounds());
    ASSERT_TRUE(back->hasRegions());
    EXPECT_EQ(back->region, f.region);
    for (int i = 0; i < 2; ++i)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(back->lower[i][c], f.lower[i][c]);
            EXPECT_EQ(back->upper[i][c], f.upper[i][c]);
            EXPECT_EQ(back->rgba[i][c], f.rgba[i][c]);  // bounds files are 32-bit float
        }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace texmap
