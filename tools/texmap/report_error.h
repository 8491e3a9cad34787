// The error of a GPU frame against a reference frame, as `texmap bench report` and
// `texmap render --check` print it: in 1/255 of the sRGB-encoded value (what an 8-bit PNG holds;
// 1.0 is one step of the PNG), each channel clamped to [0, 1] and encoded by IEC 61966-2-1.
#pragma once

#include <cstddef>

#include "core/frame.h"
#include "core/result.h"

namespace texmap::report {

struct ErrorStats {
    double rmse = 0;  // over all pixels and the RGB channels
    double p999 = 0;  // 99.9th percentile over pixels of the largest channel error
    double max = 0;   // the largest channel error
    // Pixels of `actual` with a NaN or infinite channel; each counts as an error of 255 in the
    // figures above, so a NaN can never improve them.
    size_t nanPixels = 0;
};

// Both frames must have the same size.
Result<ErrorStats> frameError(const Frame& actual, const Frame& expected);

// When an error against the truth says something about the picture. The RMSE above is a norm of
// the difference (over pixels and RGB channels, of the sRGB-encoded values), so by the triangle
// inequality a frame F measured at e = RMSE(F, T) against a truth T whose own error is
// t = RMSE(T, ideal) is at RMSE(F, ideal) in [e - t, e + t]. A figure is *resolved* when
// e >= kResolvedFactor * t: then its distance from the picture is within [e/2, 3e/2], a factor of
// two on the report's log axes; below that the truth cannot tell it from a better frame (a frame
// equal to the truth would measure 0). t is the truth's own error as estimated by its
// half-the-samples-per-axis twin (report_reference.h), or, at the GPU's own sample positions,
// kSameSamplesTruthError.
inline constexpr double kResolvedFactor = 2.0;
bool resolvedAgainst(double rmse, double truthRmse);

// The own error of a truth traced at the GPU's own sample positions (report_knobs.h, SameSamples):
// the reference is exact there but for its float32 storage, a relative rounding of at most
// u = 2^-24 per channel value v in [0, 1]. Through the sRGB encoding (slope (1.055/2.4)
// v^(1/2.4 - 1) above 0.0031308, 12.92 below) that moves the encoded value by at most
// (1.055/2.4) v^(1/2.4) u <= (1.055/2.4) u, in 1/255: 255 (1.055/2.4) 2^-24 = 6.7e-6.
double sameSamplesTruthError();

}  // namespace texmap::report
