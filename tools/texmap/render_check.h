// texmap render --check: the rendered frame's error against the CPU reference, printed after the
// frames' GPU times. The reference is the report's truth for the scene (bench_report.h): the
// scene with the render's --set overrides, then the fixed truth of every knob the scene has
// (trilinear isotropic textures, per-sample noise with its footprint clamp, box-filtered stripes
// and tiles), the report's truth pattern (16 x 16 samples per pixel, report_reference.h) and its
// twin of every other sample per axis, whose difference is the reference's own error, both read
// from the reference cache or rendered and stored there. The error is called resolved or not by
// the report's rule (report_error.h, resolvedAgainst).
#pragma once

#include "cli.h"
#include "core/frame.h"

namespace texmap::cli {

// Prints the RMSE, 99.9th percentile and maximum error (1/255 of the sRGB-encoded value) and the
// NaN pixels of `frame`, then the reference's own error and whether the RMSE is resolved (the
// render of a.positional[0] with a.overrides at a.width x a.height). Returns 0, or kExitError after
// printing why the reference could not be made.
int printRenderCheck(const Args& a, const Frame& frame);

}  // namespace texmap::cli
