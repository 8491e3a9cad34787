#include "compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <system_error>
#include <vector>

#include "json_reader.h"  // linearToSrgb

namespace texmap {

namespace {

std::string sizeText(const Frame& f) {
    return std::to_string(f.width) + "x" + std::to_string(f.height);
}

bool consistent(const Frame& f) {
    return f.width >= 0 && f.height >= 0 && f.rgba.size() == size_t(f.width) * size_t(f.height);
}

// sRGB-encoded RGB of a pixel; NaN stays NaN so that the difference can be forced to 1.
struct Encoded {
    double c[3];
};

Encoded encode(const glm::vec4& p) {
    Encoded e;
    for (int i = 0; i < 3; ++i) e.c[i] = encodeForComparison(p[i]);
    return e;
}

double channelDiff(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return 1.0;
    if (a == b) return 0.0;  // also two equal infinities
    return std::abs(a - b);
}

double maxDiff(const Encoded& a, const Encoded& b) {
    return std::max(
        {channelDiff(a.c[0], b.c[0]), channelDiff(a.c[1], b.c[1]), channelDiff(a.c[2], b.c[2])});
}

// The interval [lower, upper] of pixel i: counts it by width in the encoded space (widest
// channel), overall and per rule that widened it, and returns whether it is wider than the sum of
// its rules' caps (false when any of them has none).
bool countInterval(const Frame& expected, size_t i, const CompareOptions& options,
                   CompareStats& stats) {
    const Encoded lo = encode(expected.lower[i]), hi = encode(expected.upper[i]);
    // The width judged (unclamped), and the width on the display range [0, 1] that the
    // per-scene budgets count, as they did before values above 1 were judged.
    double width = 0, display = 0;
    for (int c = 0; c < 3; ++c) {
        width = std::max(width, channelDiff(hi.c[c], lo.c[c]));
        display = std::max(display, channelDiff(std::min(hi.c[c], 1.0), std::min(lo.c[c], 1.0)));
    }
    if (!(expected.upper[i].r > expected.lower[i].r || expected.upper[i].g > expected.lower[i].g ||
          expected.upper[i].b > expected.lower[i].b))
        return false;
    ++stats.intervalPixels;
    for (int j = 0; j < 4; ++j)
        if (display > kIntervalWidths[j] / 255.0) ++stats.intervalsWiderThan[j];
    const bool band = display > kIntervalWidths[0] / 255.0 && display <= kIntervalWidths[2] / 255.0;
    stats.intervalsInBand += band ? 1 : 0;
    const bool wideAboveOne =
        width > kIntervalWidths[2] / 255.0 && display <= kIntervalWidths[2] / 255.0;
    stats.widerThan10AboveOne += wideAboveOne ? 1 : 0;
    const uint8_t rules = expected.hasBoundRules() ? expected.boundRules[i] : 0;
    double cap = rules ? 0.0 : std::numeric_limits<double>::infinity();
    for (int r = 0; r < kBoundRuleCount; ++r) {
        if (!(rules & (1u << r))) continue;
        stats.ruleWidest[r] = std::max(stats.ruleWidest[r], width);
        stats.ruleInBand[r] += band ? 1 : 0;
        stats.ruleWiderThan10[r] += display > kIntervalWidths[2] / 255.0 ? 1 : 0;
        cap += options.ruleWidthCap[r];
    }
    const bool overCap = width > cap;
    if (overCap) {
        ++stats.overCap;
        for (int r = 0; r < kBoundRuleCount; ++r)
            if (rules & (1u << r)) ++stats.ruleOverCap[r];
    }
    return overCap;
}

// The point-value layer's sums (PointValueStats): per channel the sum of e and of e^2, and per
// 2x2 quad the sum of the pixels' H (the farthest legal value from the reference's own value).
class PointValueSums {
  public:
    PointValueSums(int w, int h)
        : quadsPerRow_((w + 1) / 2),
          quadH_(size_t(quadsPerRow_) * ((h + 1) / 2)),
          quadInvH_(quadH_.size()) {}

    void add(int x, int y, const Encoded& actual, const Encoded& value, const Encoded* lo,
             const Encoded* hi, double threshold) {
        double e[3], H[3];
        for (int c = 0; c < 3; ++c) {
            e[c] = actual.c[c] - value.c[c];
            H[c] = threshold;
            if (lo && hi) H[c] += std::max(hi->c[c] - value.c[c], value.c[c] - lo->c[c]);
        }
        // NaN fails the pixel anyway; it would make every statistic NaN.
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(e[c]) || !std::isfinite(H[c])) return;
        ++pixels_;
        const size_t q = size_t(y / 2) * quadsPerRow_ + x / 2;
        for (int c = 0; c < 3; ++c) {
            sum_[c] += e[c];
            sumSquares_ += e[c] * e[c];
            sumHSquares_ += H[c] * H[c];
            quadH_[q][c] += H[c];
            // Weighted by 1 / H^2: |w e| <= w H = 1 / H.
            sumW_[c] += 1.0 / (H[c] * H[c]);
            sumWE_[c] += e[c] / (H[c] * H[c]);
            quadInvH_[q][c] += 1.0 / H[c];
        }
    }

    PointValueStats finish() const {
        PointValueStats p;
        p.pixels = pixels_;
        if (pixels_ == 0) return p;
        const double n = double(pixels_);
        // Hoeffding: P(|sum of quad sums| >= n t) <= 2 exp(-2 n^2 t^2 / sum_q (2 A_q)^2).
        const double k = 2.0 * std::log(2.0 / kPointValueFalseAlarm);
        for (int c = 0; c < 3; ++c) {
            double sumA2 = 0;
            for (const glm::dvec3& q : quadH_) sumA2 += q[c] * q[c];
            p.meanSigned[c] = sum_[c] / n;
            p.meanBound[c] = std::sqrt(k * sumA2) / n;
            double sumB2 = 0;
            for (const glm::dvec3& q : quadInvH_) sumB2 += q[c] * q[c];
            p.weightedMean[c] = sumWE_[c] / sumW_[c];
            p.weightedBound[c] = std::sqrt(k * sumB2) / sumW_[c];
        }
        p.rmse = std::sqrt(sumSquares_ / (3.0 * n));
        p.rmseBound = std::sqrt(sumHSquares_ / (3.0 * 3.0 * n));
        return p;
    }

  private:
    int quadsPerRow_;
    std::vector<glm::dvec3> quadH_, quadInvH_;
    double sumW_[3] = {0, 0, 0}, sumWE_[3] = {0, 0, 0};
    size_t pixels_ = 0;
    double sum_[3] = {0, 0, 0};
    double sumSquares_ = 0, sumHSquares_ = 0;
};

// Covered pixels: the GPU's coverage (alpha) against the reference's non-background regions.
void countCoverage(const Frame& actual, const Frame& expected, int x, int y, CompareStats& stats) {
    const int w = expected.width, h = expected.height;
    const size_t i = size_t(y) * w + x;
    stats.coveredActual += actual.coverage[i] ? 1 : 0;
    stats.coveredExpected += expected.region[i] != 0 ? 1 : 0;
    bool background = false, surface = false;
    for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny)
        for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
            const uint32_t id = expected.region[size_t(ny) * w + nx];
            background = background || id == 0;
            surface = surface || id != 0;
        }
    stats.silhouettePixels += background && surface ? 1 : 0;
}

}  // namespace

double encodeForComparison(double linear) {
    if (std::isnan(linear)) return linear;
    if (linear > 1.0) return 1.0 + kHdrLogSlope * std::log(linear);
    return linearToSrgb(std::max(linear, 0.0));
}

Result<CompareStats> compareFrames(const Frame& actual, const Frame& expected,
                                   const CompareOptions& options, Frame* diff) {
    if (actual.width != expected.width || actual.height != expected.height)
        return makeError("frame sizes differ: actual " + sizeText(actual) + ", expected " +
                         sizeText(expected));
    if (!consistent(actual) || !consistent(expected))
        return makeError("frame pixel count does not match its size (actual " +
                         std::to_string(actual.rgba.size()) + ", expected " +
                         std::to_string(expected.rgba.size()) + " pixels for " + sizeText(actual) +
                         ")");

    const int w = expected.width, h = expected.height;
    const size_t count = size_t(w) * size_t(h);
    const double threshold = options.threshold;
    const bool regions = expected.hasRegions();
    const bool rule = options.acceptDiscontinuities && regions;
    const bool bounds = expected.hasBounds();
    const bool rules = expected.hasBoundRules();
    const bool coverage = actual.hasCoverage() && regions;

    std::vector<Encoded> act(count), exp(count);
    for (size_t i = 0; i < count; ++i) {
        act[i] = encode(actual.rgba[i]);
        exp[i] = encode(expected.rgba[i]);
    }

    CompareStats stats;
    stats.width = w;
    stats.height = h;
    stats.coverageCompared = coverage;
    if (diff) *diff = Frame(w, h);

    double sumSquares = 0;
    double worstFailing = -1, worstAny = -1;
    PointValueSums point(w, h);
    int failX = -1, failY = -1, anyX = -1, anyY = -1;
    for (int y = 0; y < h; ++y) {
        const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
        for (int x = 0; x < w; ++x) {
            const int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1);
            const size_t i = size_t(y) * w + x;
            double d = 0;
            for (int c = 0; c < 3; ++c) {
                double dc = channelDiff(act[i].c[c], exp[i].c[c]);
                sumSquares += dc * dc;
                d = std::max(d, dc);
            }
            stats.maxAbs = std::max(stats.maxAbs, d);

            bool discontinuity = false;
            if (regions) {
                const uint32_t id = expected.region[i];
                for (int ny = y0; ny <= y1 && !discontinuity; ++ny)
                    for (int nx = x0; nx <= x1; ++nx) {
                        uint32_t n = expected.region[size_t(ny) * w + nx];
                        if (n != id || n == kMixedRegion) {
                            discontinuity = true;
                            break;
                        }
                    }
                if (discontinuity) ++stats.discontinuityPixels;
            }
            if (coverage) countCoverage(actual, expected, x, y, stats);
            const bool overCap = bounds && countInterval(expected, i, options, stats);
            // The point-value layer's pixels: covered in each frame that says (PointValueStats).
            const bool covered = (!actual.hasCoverage() || actual.coverage[i]) &&
                                 (!regions || expected.region[i] != 0);
            if (covered) {
                if (bounds) {
                    const Encoded lo = encode(expected.lower[i]), hi = encode(expected.upper[i]);
                    point.add(x, y, act[i], exp[i], &lo, &hi, threshold);
                } else {
                    point.add(x, y, act[i], exp[i], nullptr, nullptr, threshold);
                }
            }

            const bool over = d > threshold;
            bool accepted = false;
            if (over) {
                ++stats.overThreshold;
                if (options.acceptDiscontinuities && bounds) {
                    // The reference's interval of legal values at this pixel (both sides of a
                    // discontinuity within the rasterizer's position error, the colours a noise
                    // material takes over the footprints the GPU may use; elsewhere just the
                    // value), widened by the threshold; encoding is monotone, so the bounds
                    // encode to bounds.
                    const Encoded lo = encode(expected.lower[i]), hi = encode(expected.upper[i]);
                    accepted = true;
                    for (int c = 0; c < 3; ++c) {
                        const double a = act[i].c[c];
                        // NaN anywhere (actual or bounds) is never legal.
                        if (std::isnan(a) || std::isnan(lo.c[c]) || std::isnan(hi.c[c]) ||
                            a < lo.c[c] - threshold || a > hi.c[c] + threshold)
                            accepted = false;
                    }
                } else if (rule && discontinuity) {
                    for (int ny = y0; ny <= y1 && !accepted; ++ny)
                        for (int nx = x0; nx <= x1; ++nx)
                            if (maxDiff(act[i], exp[size_t(ny) * w + nx]) <= threshold) {
                                accepted = true;
                                break;
                            }
                }
                if (accepted && !overCap) ++stats.acceptedAtDiscontinuity;
            }
            // An interval over its rules' caps fails whatever the value (countInterval).
            const bool failing = (over && !accepted) || overCap;
            const glm::vec4& value = expected.rgba[i];
            const bool bright = value.r > 1.0f || value.g > 1.0f || value.b > 1.0f;
            stats.brightPixels += bright ? 1 : 0;
            stats.brightFailing += bright && failing ? 1 : 0;
            if (failing) {
                ++stats.failing;
                if (d > worstFailing) worstFailing = d, failX = x, failY = y;
                if (rules)
                    for (int r = 0; r < kBoundRuleCount; ++r)
                        if (expected.boundRules[i] & (1u << r)) ++stats.ruleFailing[r];
            }
            if (d > worstAny) worstAny = d, anyX = x, anyY = y;
            if (rules)
                for (int r = 0; r < kBoundRuleCount; ++r)
                    if (expected.boundRules[i] & (1u << r)) ++stats.ruleWidened[r];

            if (diff) {
                glm::vec4& o = diff->at(x, y);
                if (failing) {
                    o = glm::vec4(1, 0, 0, 1);
                } else if (over) {
                    o = glm::vec4(0, 0, 1, 1);
                } else {
                    // threshold 0 leaves only exact matches passing, which show black.
                    double g = threshold > 0 ? std::clamp(d / (4.0 * threshold), 0.0, 1.0) : 0.0;
                    o = glm::vec4(float(g), float(g), float(g), 1.0f);
                }
            }
        }
    }

    stats.point = point.finish();
    stats.rmse = count ? std::sqrt(sumSquares / (3.0 * double(count))) : 0.0;
    stats.psnr = stats.rmse > 0 ? 20.0 * std::log10(1.0 / stats.rmse)
                                : std::numeric_limits<double>::infinity();
    if (failX >= 0) {
        stats.worstX = failX, stats.worstY = failY;
    } else {
        stats.worstX = anyX, stats.worstY = anyY;
    }
    return stats;
}

std::string formatStats(const CompareStats& s, const CompareOptions& options) {
    const double pixels = double(s.width) * double(s.height);
    auto pct = [&](size_t n) { return pixels > 0 ? 100.0 * double(n) / pixels : 0.0; };
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "size:                      %dx%d\n"
                  "threshold:                 %.6f (%.2f/255, sRGB-encoded, log above 1)\n"
                  "max abs error:             %.6f (%.2f/255)\n"
                  "RMSE:                      %.6f (%.3f/255)\n"
                  "PSNR:                      %.2f dB\n"
                  "pixels over threshold:     %zu (%.4f%%)\n"
                  "discontinuity pixels:      %zu\n"
                  "accepted at discontinuity: %zu (either-side rule %s)\n"
                  "failing pixels:            %zu (%.4f%%)\n"
                  "bright pixels (> 1):       %zu (%zu failing; judged unclamped)\n"
                  "worst pixel:               (%d, %d)",
                  s.width, s.height, options.threshold, options.threshold * 255.0, s.maxAbs,
                  s.maxAbs * 255.0, s.rmse, s.rmse * 255.0, s.psnr, s.overThreshold,
                  pct(s.overThreshold), s.discontinuityPixels, s.acceptedAtDiscontinuity,
                  options.acceptDiscontinuities ? "on" : "off", s.failing, pct(s.failing),
                  s.brightPixels, s.brightFailing, s.worstX, s.worstY);
    std::string out = buf;
    std::snprintf(buf, sizeof buf,
                  "\njudged by an interval:     %zu (%.4f%%); wider than 2/255: %zu, 4/255: %zu, "
                  "10/255: %zu (%.4f%%), 32/255: %zu",
                  s.intervalPixels, pct(s.intervalPixels), s.intervalsWiderThan[0],
                  s.intervalsWiderThan[1], s.intervalsWiderThan[2], pct(s.intervalsWiderThan[2]),
                  s.intervalsWiderThan[3]);
    out += buf;
    std::snprintf(buf, sizeof buf,
                  "; 2-10/255 band: %zu (%.4f%%); wider than 10/255 only above 1: %zu; over "
                  "their caps: %zu",
                  s.intervalsInBand, pct(s.intervalsInBand), s.widerThan10AboveOne, s.overCap);
    out += buf;
    out += "\nwidened by rule (failing):";
    for (int r = 0; r < kBoundRuleCount; ++r) {
        std::snprintf(buf, sizeof buf, " %s %zu (%zu)", boundRuleName(r), s.ruleWidened[r],
                      s.ruleFailing[r]);
        out += buf;
    }
    out += "\nwidest interval by rule (2-10/255 band, >10/255, cap, over cap):";
    for (int r = 0; r < kBoundRuleCount; ++r) {
        const double cap = options.ruleWidthCap[r];
        char capText[32] = "none";
        if (std::isfinite(cap)) std::snprintf(capText, sizeof capText, "%.2f/255", cap * 255.0);
        std::snprintf(buf, sizeof buf, "\n  %-10s %8.2f/255 (%zu, %zu, %s, %zu)", boundRuleName(r),
                      s.ruleWidest[r] * 255.0, s.ruleInBand[r], s.ruleWiderThan10[r], capText,
                      s.ruleOverCap[r]);
        out += buf;
    }
    out += "\n" + formatPointValues(s.point);
    if (s.coverageCompared) {
        std::snprintf(buf, sizeof buf,
                      "\ncovered pixels:            %zu actual, %zu expected (silhouette "
                      "allowance %zu)",
                      s.coveredActual, s.coveredExpected, s.silhouettePixels);
        out += buf;
    }
    return out;
}

std::string formatPointValues(const PointValueStats& p) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "point values (%zu covered pixels, /255 encoded): mean signed R %+.3f G %+.3f "
                  "B %+.3f (bounds %.3f %.3f %.3f), RMSE %.3f (bound %.3f): %s",
                  p.pixels, p.meanSigned[0] * 255.0, p.meanSigned[1] * 255.0,
                  p.meanSigned[2] * 255.0, p.meanBound[0] * 255.0, p.meanBound[1] * 255.0,
                  p.meanBound[2] * 255.0, p.rmse * 255.0, p.rmseBound * 255.0,
                  p.withinBounds()      ? "within"
                  : p.meanWithinBound() ? "RMSE OUTSIDE its bound"
                  : p.rmseWithinBound() ? "mean OUTSIDE its bound"
                                        : "mean and RMSE OUTSIDE their bounds");
    std::string out = buf;
    std::snprintf(
        buf, sizeof buf,
        "; diagnostic, not gated: weighted mean R %+.3f G %+.3f B %+.3f (bounds %.3f %.3f %.3f)",
        p.weightedMean[0] * 255.0, p.weightedMean[1] * 255.0, p.weightedMean[2] * 255.0,
        p.weightedBound[0] * 255.0, p.weightedBound[1] * 255.0, p.weightedBound[2] * 255.0);
    return out + buf;
}

Result<std::string> writeComparisonImages(const std::string& dir, const Frame& actual,
                                          const Frame& expected, const Frame& diff) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError(dir + ": cannot create directory: " + ec.message());
    const fs::path base(dir);
    TEXMAP_TRY(writeFrame((base / "actual.png").string(), actual));
    TEXMAP_TRY(writeFrame((base / "expected.png").string(), expected));
    if (!diff.rgba.empty()) TEXMAP_TRY(writeFrame((base / "diff.png").string(), diff));
    TEXMAP_TRY(writeFrame((base / "actual.exr").string(), actual));
    TEXMAP_TRY(writeFrame((base / "expected.exr").string(), expected));
    return dir;
}

}  // namespace texmap
