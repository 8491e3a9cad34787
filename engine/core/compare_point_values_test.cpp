// The comparison's point-value layer (mean signed error and RMSE against the reference's own
// value, with their derived bounds), its unclamped HDR encoding and the width caps per rule
// (docs/tolerances-point-values.md), on frames made by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/compare.h"
#include "core/json_reader.h"
#include "core/width_caps.h"

namespace texmap {
namespace {

// A reference frame of one linear value, a single region, point-valued bounds (no interval).
Frame pointReference(int w, int h, float value) {
    Frame f(w, h);
    for (glm::vec4& p : f.rgba) p = glm::vec4(value, value, value, 1.0f);
    f.region.assign(f.rgba.size(), 1);
    f.lower = f.rgba;
    f.upper = f.rgba;
    f.boundRules.assign(f.rgba.size(), 0);
    return f;
}

// The GPU's frame: the reference's values times `gain`, covered everywhere.
Frame gained(const Frame& reference, float gain) {
    Frame f(reference.width, reference.height);
    for (size_t i = 0; i < f.rgba.size(); ++i)
        f.rgba[i] = glm::vec4(glm::vec3(reference.rgba[i]) * gain, 1.0f);
    f.coverage.assign(f.rgba.size(), 1);
    return f;
}

const float kMidGrey = float(srgbToLinear(128.0 / 255.0));

TEST(ComparisonEncoding, ContinuesSrgbAboveOneWithItsSlope) {
    EXPECT_DOUBLE_EQ(encodeForComparison(1.0), 1.0);
    EXPECT_DOUBLE_EQ(encodeForComparison(0.5), linearToSrgb(0.5));
    EXPECT_EQ(encodeForComparison(-0.25), 0.0);
    EXPECT_TRUE(std::isnan(encodeForComparison(std::nan(""))));
    const double h = 1e-6;
    const double below = (encodeForComparison(1.0) - encodeForComparison(1.0 - h)) / h;
    const double above = (encodeForComparison(1.0 + h) - encodeForComparison(1.0)) / h;
    EXPECT_NEAR(below, kHdrLogSlope, 1e-5);
    EXPECT_NEAR(above, kHdrLogSlope, 1e-5);
    // Monotone and unbounded: 100 encodes above 10, which encodes above 1.
    EXPECT_GT(encodeForComparison(100.0), encodeForComparison(10.0));
    EXPECT_GT(encodeForComparison(10.0), 1.5);
}

TEST(ComparisonEncoding, ValuesAboveOneAreJudgedRelatively) {
    // The threshold 2/255 allows a relative error of (2/255) / s = 1.78% above 1, at every
    // exposure: 1% passes, 5% fails, at 1.5 and at 40 alike (clamped, all would pass).
    for (float value : {1.5f, 40.0f}) {
        const Frame reference = pointReference(4, 4, value);
        auto onePercent = compareFrames(gained(reference, 1.01f), reference, CompareOptions{});
        ASSERT_TRUE(onePercent);
        EXPECT_EQ(onePercent->failing, 0u) << value;
        EXPECT_EQ(onePercent->brightPixels, 16u);
        auto fivePercent = compareFrames(gained(reference, 1.05f), reference, CompareOptions{});
        ASSERT_TRUE(fivePercent);
        EXPECT_EQ(fivePercent->failing, 16u) << value;
        EXPECT_EQ(fivePercent->brightFailing, 16u);
    }
    // Just below 1 nothing changed: a pixel at 0.9 is not bright.
    auto dim = compareFrames(gained(pointReference(2, 2, 0.9f), 1.0f), pointReference(2, 2, 0.9f),
                             CompareOptions{});
    ASSERT_TRUE(dim);
    EXPECT_EQ(dim->brightPixels, 0u);
}

TEST(PointValues, IdenticalFramesHaveNoErrorWithinTheBound) {
    const Frame reference = pointReference(16, 16, kMidGrey);
    auto s = compareFrames(gained(reference, 1.0f), reference, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->point.pixels, 256u);
    EXPECT_EQ(s->point.meanSigned[0], 0.0);
    EXPECT_EQ(s->point.rmse, 0.0);
    EXPECT_GT(s->point.meanBound[0], 0.0);
    EXPECT_TRUE(s->point.withinBounds());
}

TEST(PointValues, TheMeanBoundFollowsHoeffdingOverQuads) {
    // Point-valued pixels: H = threshold t everywhere, a quad sums 4t, N / 4 quads:
    // bound = sqrt(2 ln(2 / p) (N / 4) (4 t)^2) / N = 2 t sqrt(2 ln(2 / p) / N).
    const Frame reference = pointReference(64, 64, kMidGrey);
    auto s = compareFrames(gained(reference, 1.0f), reference, CompareOptions{});
    ASSERT_TRUE(s);
    const double t = 2.0 / 255.0, n = 64.0 * 64.0;
    const double expected = 2.0 * t * std::sqrt(2.0 * std::log(2.0 / kPointValueFalseAlarm) / n);
    EXPECT_NEAR(s->point.meanBound[1], expected, 1e-12);
    // The RMSE bound: the RMS of a uniform spread over [-t, t], t / sqrt(3).
    EXPECT_NEAR(s->point.rmseBound, t / std::sqrt(3.0), 1e-12);
}

TEST(PointValues, AOnePercentGainFailsTheMeanButNoPixel) {
    // Mid grey times 1.01 moves each encoded value by about 0.6/255: no pixel fails, the mean
    // does (its bound over 64x64 point-valued pixels is about 0.33/255).
    const Frame reference = pointReference(64, 64, kMidGrey);
    auto s = compareFrames(gained(reference, 1.01f), reference, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->failing, 0u);
    EXPECT_GT(s->point.meanSigned[0], 0.5 / 255.0);
    EXPECT_FALSE(s->point.meanWithinBound()) << formatPointValues(s->point);
    EXPECT_TRUE(s->point.rmseWithinBound());  // the RMSE's bound is the looser one
    EXPECT_NE(formatPointValues(s->point).find("mean OUTSIDE"), std::string::npos);
}

// The reference's mid grey with +-`steps`/255 (encoded) in a checkerboard: mean 0, RMSE steps.
Frame checkerNoise(const Frame& reference, double steps) {
    Frame actual = gained(reference, 1.0f);
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            const double e = linearToSrgb(kMidGrey) + ((x + y) % 2 ? steps : -steps) / 255.0;
            actual.at(x, y) = glm::vec4(glm::vec3(float(srgbToLinear(e))), 1.0f);
        }
    return actual;
}

TEST(PointValues, ZeroMeanNoiseWithinTheRmseBoundPasses) {
    // +-1/255: the mean is 0, the RMSE 1/255, inside 2/255 / sqrt(3) = 1.15/255.
    const Frame reference = pointReference(32, 32, kMidGrey);
    auto s = compareFrames(checkerNoise(reference, 1.0), reference, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->point.meanSigned[0], 0.0, 1e-6);
    EXPECT_NEAR(s->point.rmse * 255.0, 1.0, 1e-3);
    EXPECT_TRUE(s->point.withinBounds()) << formatPointValues(s->point);
}

TEST(PointValues, ErrorsNearTheThresholdEverywhereFailTheRmse) {
    // +-1.5/255 at every pixel: each passes the 2/255 rule and the mean is 0, but errors that
    // fill the threshold everywhere are more than a uniform spread over it.
    const Frame reference = pointReference(32, 32, kMidGrey);
    auto s = compareFrames(checkerNoise(reference, 1.5), reference, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->failing, 0u);
    EXPECT_TRUE(s->point.meanWithinBound());
    EXPECT_FALSE(s->point.rmseWithinBound()) << formatPointValues(s->point);
}

TEST(PointValues, OnlyPixelsCoveredInBothFramesCount) {
    Frame reference = pointReference(8, 8, kMidGrey);
    Frame actual = gained(reference, 1.0f);
    for (int x = 0; x < 8; ++x) reference.region[x] = 0;     // row 0: background
    for (int x = 0; x < 8; ++x) actual.coverage[8 + x] = 0;  // row 1: the GPU drew nothing
    for (int x = 0; x < 16; ++x) actual.rgba[x] *= 1.5f;     // neither row counts
    auto s = compareFrames(actual, reference, CompareOptions{});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->point.pixels, 48u);
    EXPECT_EQ(s->point.meanSigned[2], 0.0);
}

TEST(PointValues, WideIntervalsWidenTheMeanBound) {
    // Intervals of +-10/255 around the value: H = 12/255 per pixel, six times the point-valued
    // bound, and the 1% gain is inside it.
    Frame reference = pointReference(64, 64, kMidGrey);
    for (size_t i = 0; i < reference.rgba.size(); ++i) {
        const double e = linearToSrgb(kMidGrey);
        reference.lower[i] = glm::vec4(glm::vec3(float(srgbToLinear(e - 10.0 / 255.0))), 1.0f);
        reference.upper[i] = glm::vec4(glm::vec3(float(srgbToLinear(e + 10.0 / 255.0))), 1.0f);
        reference.boundRules[i] = kRuleTexture;
    }
    auto s = compareFrames(gained(reference, 1.01f), reference, CompareOptions{});
    ASSERT_TRUE(s);
    const double t = 2.0 / 255.0, n = 64.0 * 64.0;
    const double pointBound = 2.0 * t * std::sqrt(2.0 * std::log(2.0 / kPointValueFalseAlarm) / n);
    EXPECT_NEAR(s->point.meanBound[0], 6.0 * pointBound, 1e-3 * pointBound);
    EXPECT_TRUE(s->point.meanWithinBound());
}

// A frame of one pixel judged by an interval of `width`/255 (encoded) that `rules` widened.
Frame oneInterval(double width, uint8_t rules) {
    Frame f = pointReference(1, 1, kMidGrey);
    const double e = linearToSrgb(kMidGrey);
    f.lower[0] = glm::vec4(glm::vec3(float(srgbToLinear(e - 0.5 * width / 255.0))), 1.0f);
    f.upper[0] = glm::vec4(glm::vec3(float(srgbToLinear(e + 0.5 * width / 255.0))), 1.0f);
    f.boundRules[0] = rules;
    return f;
}

TEST(WidthCaps, AnIntervalOverItsRuleCapFails) {
    CompareOptions options;
    options.ruleWidthCap[3] = 10.0 / 255.0;  // the background rule
    const Frame wide = oneInterval(20.0, kRuleBackground);
    auto over = compareFrames(gained(wide, 1.0f), wide, options);  // the exact value, even
    ASSERT_TRUE(over);
    EXPECT_EQ(over->overCap, 1u);
    EXPECT_EQ(over->ruleOverCap[3], 1u);
    EXPECT_EQ(over->failing, 1u);
    EXPECT_EQ(over->ruleFailing[3], 1u);
    EXPECT_NEAR(over->ruleWidest[3] * 255.0, 20.0, 1e-3);
    // Within the cap it passes; and with another rule beside it whose cap is not derived
    // (position), the pixel has no cap.
    const Frame narrow = oneInterval(8.0, kRuleBackground);
    auto within = compareFrames(gained(narrow, 1.0f), narrow, options);
    ASSERT_TRUE(within);
    EXPECT_EQ(within->failing, 0u);
    EXPECT_EQ(within->ruleInBand[3], 1u);
    EXPECT_EQ(within->intervalsInBand, 1u);
    const Frame both = oneInterval(20.0, kRuleBackground | kRulePosition);
    auto uncapped = compareFrames(gained(both, 1.0f), both, options);
    ASSERT_TRUE(uncapped);
    EXPECT_EQ(uncapped->failing, 0u);
    EXPECT_NE(formatStats(*over, options).find("10.00/255, 1)"), std::string::npos)
        << formatStats(*over, options);
}

TEST(WidthCaps, LatLongBackgroundCapIsTheWidestWindowRange) {
    // 16x8 with an error of 1/32 in u and v: 0.5 texel in u (4 columns), 0.25 in v (3 rows).
    // A ramp in v, 0.1 + 0.1 y: the widest range over 3 rows is 0.2 linear, at the top rows
    // (where the encoding is steepest).
    Frame panorama(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) panorama.at(x, y) = glm::vec4(0.1f + 0.1f * float(y));
    const double cap = latLongBackgroundWidthCap(panorama, 1.0, 1.0 / 32.0);
    double expected = 0;
    for (int y = 0; y + 3 <= 8; ++y)
        expected = std::max(expected, encodeForComparison(double(0.1f + 0.1f * float(y + 2))) -
                                          encodeForComparison(double(0.1f + 0.1f * float(y))));
    EXPECT_NEAR(cap, expected, 1e-9);
    // One bright column: some window holds it and its neighbours.
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) panorama.at(x, y) = glm::vec4(x == 0 ? 4.0f : 0.5f);
    EXPECT_NEAR(latLongBackgroundWidthCap(panorama, 1.0, 1.0 / 32.0),
                encodeForComparison(4.0) - encodeForComparison(0.5), 1e-9);
    // The intensity scales the texels before they are encoded.
    EXPECT_NEAR(latLongBackgroundWidthCap(panorama, 2.0, 1.0 / 32.0),
                encodeForComparison(8.0) - encodeForComparison(1.0), 1e-9);
}

}  // namespace
}  // namespace texmap
