// A check of one GPU texture lookup in the manner of the Khronos CTS's tcuTexLookupVerifier
// (written independently from the Vulkan spec's rules): a result passes if it lies within
// colorThreshold, per channel, of SOME result that the spec allows under the device's precision.
//
// The legal set, per lookup:
//  - Coordinates. Each normalized coordinate c may be off by its float precision,
//    e = 2^(exponent(c) - coordBits) (0 for c = 0), and the unnormalized one u = c * size by a
//    further 2^-subTexelBits of a texel (subTexelPrecisionBits: "the number of fraction bits
//    retained" of frac(u - 0.5), and the same bound for the nearest index). So
//    u in [(c - e) * size - 2^-subTexelBits, (c + e) * size + 2^-subTexelBits].
//  - Nearest: every texel floor(u) over that interval (each wrapped, border texels replaced).
//  - Linear: for every i0 = floor(u - 0.5) over the interval, alpha over the part of the interval
//    in [i0, i0 + 1], i.e. [max(u_lo - 0.5 - i0, 0), min(u_hi - 0.5 - i0, 1)]; likewise beta,
//    gamma. The blend is multilinear in (alpha, beta, gamma), so per channel its values over the
//    weight box form the interval spanned by the box's corners.
//  - Cube: every face the perturbed direction can select as major axis (each component off by
//    its float precision), each with its face coordinates and their error (the direction's error
//    propagated through s_c / |r_c| plus the face coordinate's own float precision); texels as
//    the sampler reads them (clamped for nearest, edge handling for linear).
//  - Levels: any lambda in lambdaRange (clamped to [minLod, maxLod]): magFilter on level 0 if the
//    range reaches lambda <= 0, minFilter if it reaches lambda > 0. MipmapMode::Nearest: every
//    level that ceil(d' + 0.5) - 1 (preferred) or floor(d' + 0.5) (alternative) gives for d' in
//    the range; Linear: for every d_hi = floor(d') in the range, the blend factor delta over the
//    range's part in [d_hi, d_hi + 1], blended per channel with interval arithmetic.
//  - The per-channel interval approximation (as the CTS's isInColorBounds): a candidate is one
//    choice of texels (nearest) or of i0/j0/k0 and levels (linear); for each, the legal values
//    are a per-channel box, and the result passes if it is within colorThreshold of one box in
//    every channel.
// A coordinate range of more than 32 texel candidates on one axis (a coordinate with almost no
// precision) makes the whole level legal: its box is the hull of all its texels (and the border).
#pragma once

#include <glm/glm.hpp>
#include <utility>

#include "sampler.h"

namespace texmap::reference {

struct LookupPrecision {
    int subTexelBits = 8;  // VkPhysicalDeviceLimits::subTexelPrecisionBits (lavapipe: 8)
    int mipmapBits = 4;    // VkPhysicalDeviceLimits::mipmapPrecisionBits
    int coordBits = 20;    // float precision of the coordinate (the CTS uses 20; 10 for cubes)
    // An absolute error of each normalized coordinate on top (2D and 3D lookups), e.g. from the
    // shader arithmetic that computed it (a lat-long lookup's atan/acos).
    double absoluteCoordError = 0.0;
    // Per channel, in the texture's value space: 2/255 nearest, 4/255 filtered on RGBA8 (CTS).
    glm::dvec4 colorThreshold{2.0 / 255.0};
};

// Widens an LOD interval by 2^-mipmapBits on each side ("The LOD must be computed with
// mipmapPrecisionBits of accuracy"; the same bound covers the quantisation of the blend factor
// delta). verifyLookup does NOT widen: pass it the union of lodInterval over the pixel and its
// neighbours, widened with this (the CTS's computeLodBoundsFromDerivates + clampLodBounds).
std::pair<double, double> widenLodRange(std::pair<double, double> range, const LookupPrecision& p);

// legal: whether `result` is within colorThreshold of a legal value in every channel.
// distance: the least, over the candidates, of the largest per-channel distance from the
// candidate's interval (0 inside it; +inf for a NaN result): for diagnostics.
struct Verdict {
    bool legal;
    double distance;
};
// coord: normalized (s, t, r) as for sampleLod (2D ignores r; cube: a direction vector);
// lambdaRange: the interval of final LODs (after bias and clamping) the device may have used.
Verdict verifyLookup(const Texture& t, const SamplerState& s, glm::dvec3 coord,
                     std::pair<double, double> lambdaRange, glm::dvec4 result,
                     const LookupPrecision& p);

// The float precision the verifier assumes for a coordinate value: 2^(exponent(x) - bits) for
// finite nonzero x, 0 for x = 0 (the CTS's computeFloatingPointError, up to its last ulp).
double coordinateError(double x, int bits);

// The per-channel hull of every legal result (before the colour threshold): what a frame's
// lower/upper bounds hold at a textured pixel. Looser than verifyLookup (a union of boxes).
std::pair<glm::dvec4, glm::dvec4> legalRange(const Texture& t, const SamplerState& s,
                                             glm::dvec3 coord,
                                             std::pair<double, double> lambdaRange,
                                             const LookupPrecision& p);

}  // namespace texmap::reference
