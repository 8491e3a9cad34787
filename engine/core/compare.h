// Compares a rendered frame with a reference frame in the sRGB-encoded space a PNG holds (continued
// above 1, so HDR values are judged unclamped), with an "either side" allowance at discontinuities
// (silhouettes, hard texture edges, creases) where a sub-pixel shift legitimately changes which
// side a pixel shows; beside the per-pixel rule, a point-value layer (mean and RMSE) and width
// caps per bound rule (docs/tolerances-point-values.md).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "frame.h"
#include "result.h"

namespace texmap {

// The interval widths the statistics count, in 1/255 of the sRGB-encoded value.
inline constexpr double kIntervalWidths[4] = {2.0, 4.0, 10.0, 32.0};

// The comparison's encoding of a linear value (docs/tolerances-point-values.md, "HDR"): sRGB
// (IEC 61966-2-1) on [0, 1], continued above 1 by 1 + s ln v with s = kHdrLogSlope, the sRGB
// curve's slope at 1 (the curve and its slope are continuous there), so values above 1 are judged
// unclamped. Above 1 an encoded difference t is a relative difference of about t / s in linear:
// the threshold 2/255 allows 1.78%, the relative step it allows at 1, at every exposure.
// Negative values clamp to 0; NaN stays NaN.
inline constexpr double kHdrLogSlope = 1.055 / 2.4;  // d/dv (1.055 v^(1/2.4) - 0.055) at v = 1
double encodeForComparison(double linear);

// The false-alarm probability the point-value layer's mean bound is derived for (Hoeffding's
// inequality, docs/tolerances-point-values.md).
inline constexpr double kPointValueFalseAlarm = 1e-6;

struct CompareOptions {
    double threshold = 2.0 / 255.0;     // per channel, on encoded values (encodeForComparison)
    bool acceptDiscontinuities = true;  // apply the either-side rule (needs expected regions)
    // Per bound rule i (BoundRule bit 1 << i), the widest interval (encoded, widest RGB channel)
    // the rule can legally produce where one is derived (docs/tolerances-point-values.md, "Width
    // caps"); infinity where none is. A pixel widened by rules whose caps are all finite must not
    // be wider than their sum: a wider one counts as failing (an interval that lets through
    // almost anything is a reference error, not a pass).
    double ruleWidthCap[kBoundRuleCount] = {
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

// The point-value layer beside the intervals (docs/tolerances-point-values.md): over the pixels
// covered in both frames (the GPU's coverage and the reference's non-background regions; a frame
// without them leaves it out of the choice), the error e = encoded(actual) - encoded(expected.rgba)
// against the reference's own value, not its interval.
struct PointValueStats {
    size_t pixels = 0;
    double meanSigned[3] = {0, 0, 0};  // per RGB channel, the mean of e
    double rmse = 0;                   // over the pixels and the three channels
    // The derived bounds. Mean: the legal choices of each pixel (either side of an edge, the LOD
    // and sub-texel position, the footprint, the threshold) resample the same signal and so do
    // not bias it; each lies within H = (the farther end of [lower, upper] from the value) +
    // threshold of the value, and the device's 2x2 quads choose independently (a quad shares
    // its derivatives and LOD). Hoeffding's inequality on the quad sums then bounds |mean e| by
    // sqrt(2 ln(2 / kPointValueFalseAlarm) sum_q (sum_{i in q} H_i)^2) / N, per channel.
    double meanBound[3] = {0, 0, 0};
    // RMSE: errors spread uniformly over each pixel's legal range [-H, H] have a mean square of
    // H^2 / 3; the bound is sqrt(mean over pixels and channels of H^2 / 3).
    double rmseBound = 0;
    // A diagnostic, not gated: the mean weighted by 1 / H^2 (each pixel by its certainty) and
    // its Hoeffding bound sqrt(2 ln(2 / p) sum_q (sum_{i in q} 1 / H_i)^2) / sum_i H_i^-2. It
    // sees a small bias through wide intervals, and also the filtered textures' systematic
    // offsets that the bound does not model (docs/tolerances-point-values.md).
    double weightedMean[3] = {0, 0, 0}, weightedBound[3] = {0, 0, 0};
    bool meanWithinBound() const {
        for (int c = 0; c < 3; ++c)
            if (!(std::abs(meanSigned[c]) <= meanBound[c])) return false;
        return true;
    }
    bool rmseWithinBound() const { return rmse <= rmseBound; }
    bool withinBounds() const { return meanWithinBound() && rmseWithinBound(); }
};

struct CompareStats {
    int width = 0, height = 0;
    double maxAbs = 0;         // max over pixels and RGB of |encoded(actual) - encoded(expected)|
    double rmse = 0;           // over all pixels and RGB channels, encoded values
    double psnr = 0;           // 20*log10(1/rmse) dB (infinity when rmse == 0)
    size_t overThreshold = 0;  // pixels with any channel difference > threshold
    // Pixels whose 3x3 neighbourhood in expected has more than one region id (or a mixed id);
    // counted whenever expected has regions, even if the rule is off.
    size_t discontinuityPixels = 0;
    size_t acceptedAtDiscontinuity = 0;  // over threshold but accepted by the either-side rule
    // overThreshold - acceptedAtDiscontinuity, and the pixels over their rules' width caps.
    size_t failing = 0;
    // Pixels the expected frame judges by an interval (upper > lower in some channel), and how
    // many of those intervals are wider than kIntervalWidths[j] / 255 (sRGB-encoded, the widest
    // RGB channel): the budget each scene test states.
    size_t intervalPixels = 0;
    size_t intervalsWiderThan[4] = {0, 0, 0, 0};
    // Intervals wider than 2/255 and at most 10/255 (the band the >10/255 budgets leave out).
    // These counts, the per-scene budgets' measure, take the width on the display range [0, 1]
    // (the encoded bounds clamped at 1) as they did before values above 1 were judged; the
    // intervals wider than 10/255 only above 1 are counted apart.
    size_t intervalsInBand = 0;
    size_t widerThan10AboveOne = 0;
    // Per bound rule i (BoundRule bit 1 << i, frame.h): the pixels it widened and the failing
    // pixels among them (a defect must land inside the pixels its rule widens).
    size_t ruleWidened[kBoundRuleCount] = {0, 0, 0, 0};
    size_t ruleFailing[kBoundRuleCount] = {0, 0, 0, 0};
    // Per rule: the widest interval among its pixels (encoded, widest channel), its pixels in the
    // 2-10/255 band and wider than 10/255, and those over the rule's cap (options.ruleWidthCap;
    // they count as failing).
    double ruleWidest[kBoundRuleCount] = {0, 0, 0, 0};
    size_t ruleInBand[kBoundRuleCount] = {0, 0, 0, 0};
    size_t ruleWiderThan10[kBoundRuleCount] = {0, 0, 0, 0};
    size_t ruleOverCap[kBoundRuleCount] = {0, 0, 0, 0};
    size_t overCap = 0;  // pixels whose interval is wider than the sum of its rules' caps
    // Pixels whose reference value exceeds 1 in some channel (judged unclamped: HDR), and the
    // failing pixels among them.
    size_t brightPixels = 0, brightFailing = 0;
    PointValueStats point;
    // With actual.coverage and expected regions: covered (non-background) pixels in each, and
    // the allowance: expected pixels whose 3x3 neighbourhood holds both background and surface
    // (a silhouette may move across them).
    bool coverageCompared = false;
    size_t coveredActual = 0, coveredExpected = 0, silhouettePixels = 0;
    // The failing pixel with the largest difference, or the largest difference overall if none
    // fails (the first such pixel in row order; -1 for an empty frame).
    int worstX = -1, worstY = -1;
};

// Encoded values are encodeForComparison(v) (sRGB, continued above 1); a NaN channel (in either
// frame) counts as a difference of 1 and so always fails. Either-side rule
// (options.acceptDiscontinuities and expected.hasRegions()): if the expected frame has bounds, a
// pixel over threshold passes when every RGB channel of actual lies within threshold of
// [expected.lower, expected.upper] (the reference's legal values at that pixel; equal to the value
// where nothing is uncertain); without bounds, a discontinuity pixel over threshold passes when
// some expected pixel q in its 3x3 neighbourhood (clipped at the border) has all RGB channels
// within threshold of actual. If diff is given it receives a linear RGBA image of the same size:
// passing pixels grey = clamp(max |delta| / (4 * threshold), 0, 1), failing pixels red, accepted
// ones blue, alpha 1. Different sizes are an Error.
Result<CompareStats> compareFrames(const Frame& actual, const Frame& expected,
                                   const CompareOptions& options, Frame* diff = nullptr);

// A readable multi-line block (no trailing newline) of the statistics.
std::string formatStats(const CompareStats& stats, const CompareOptions& options);

// One line: the point-value layer's means, RMSE and their bounds, in 1/255 of the encoded value.
std::string formatPointValues(const PointValueStats& point);

// Writes <dir>/actual.png, expected.png, diff.png, actual.exr and expected.exr, creating dir, and
// returns dir. An empty diff (no pixels) is skipped.
Result<std::string> writeComparisonImages(const std::string& dir, const Frame& actual,
                                          const Frame& expected, const Frame& diff);

}  // namespace texmap
