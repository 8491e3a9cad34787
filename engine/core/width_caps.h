// Derived maxima of the intervals' widths, per bound rule (CompareOptions::ruleWidthCap;
// docs/tolerances-point-values.md, "Width caps"): the widest interval a rule's error model can
// produce, so that an interval wider than that is a reference error, not a pass.
#pragma once

#include "frame.h"

namespace texmap {

// The background rule on a latitude-longitude panorama: the GPU's u and v may each be off by
// `uvError` (the spec's atan/acos bound, 2^-11), that is uvError * width texels in u and
// uvError * height in v. Every bilinear lookup within that reach of the exact point takes a
// convex combination of the texels whose footprints it touches: over a reach of 2r texels, the
// lower-left texel takes at most ceil(2r) + 1 positions, so the texels lie in a window of
// ceil(2 r_u) + 2 columns (u wraps) by ceil(2 r_v) + 2 rows (v clamps). The interval's width
// is at most the largest encoded range (encodeForComparison, times `intensity`) of one channel
// over any such window of the panorama. Returns 0 for an empty panorama.
double latLongBackgroundWidthCap(const Frame& panorama, double intensity, double uvError);

}  // namespace texmap
