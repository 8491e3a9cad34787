#include "width_caps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "compare.h"

namespace texmap {

namespace {

// Texels a bilinear footprint can touch along one axis when the point moves over `reach` texels
// either way: the lower texel takes ceil(2 reach) + 1 positions, its neighbour one more. The
// float precision of the coordinate (2^-20, the CTS's coordBits) is added to the reach.
int windowTexels(double reach) {
    return int(std::ceil(2.0 * reach + std::ldexp(1.0, -20))) + 2;
}

}  // namespace

double latLongBackgroundWidthCap(const Frame& panorama, double intensity, double uvError) {
    const int w = panorama.width, h = panorama.height;
    if (w <= 0 || h <= 0) return 0.0;
    const int cols = std::min(w, windowTexels(uvError * w));
    const int rows = std::min(h, windowTexels(uvError * h));
    double cap = 0;
    for (int c = 0; c < 3; ++c) {
        // The encoded texels of channel c, then the range over each window: columns first (u
        // wraps), then rows (v clamps: a window that would leave the image is the one at its
        // edge, which holds the clamped rows).
        std::vector<double> lo(size_t(w) * h), hi(size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double l = std::numeric_limits<double>::infinity(), u = -l;
                for (int i = 0; i < cols; ++i) {
                    const double e =
                        encodeForComparison(intensity * double(panorama.at((x + i) % w, y)[c]));
                    l = std::min(l, e);
                    u = std::max(u, e);
                }
                lo[size_t(y) * w + x] = l;
                hi[size_t(y) * w + x] = u;
            }
        for (int y = 0; y + rows <= h; ++y)
            for (int x = 0; x < w; ++x) {
                double l = std::numeric_limits<double>::infinity(), u = -l;
                for (int j = 0; j < rows; ++j) {
                    l = std::min(l, lo[size_t(y + j) * w + x]);
                    u = std::max(u, hi[size_t(y + j) * w + x]);
                }
                cap = std::max(cap, u - l);
            }
    }
    return cap;
}

}  // namespace texmap
