// A CPU texture sampler following Vulkan's rules (Vulkan spec, chapter "Image Operations",
// chapters/textures.adoc), in double precision: the reference the GPU's texture lookups are
// checked against (see lookup_verifier.h for the check with the device's precision).
//
// What it implements, by spec section:
//  - "Scale Factor Operation", "LOD Operation": computeLod, lodInterval (isotropic only: the
//    anisotropic scheme is implementation-defined and not modelled).
//  - "Image Level(s) Selection": nearest(d') with the preferred rule ceil(d' + 0.5) - 1, and the
//    two-level blend for VK_SAMPLER_MIPMAP_MODE_LINEAR.
//  - "(s,t,r,q,a) to (u,v,w,a) Transformation" and "(u,v,w,a) to (i,j,k,l,n) Transformation":
//    u = s * width_level; nearest i = floor(u); linear i0 = floor(u - 0.5), alpha = frac(u - 0.5).
//    No sub-texel quantisation (the ideal result; the verifier models subTexelPrecisionBits).
//  - "Wrapping Operation": wrapIndex, applied to each integer index separately.
//  - "Texel Replacement": border texels take SamplerState::border.
//  - "Cube Map Face Selection", "Cube Map Coordinate Transformation", "Cube Map Derivative
//    Transformation", "Cube Map Edge Handling" (seamless; corners average the three texels).
// Not modelled: anisotropy, array layers, offsets, reduction modes, unnormalized coordinates.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

namespace texmap::reference {

enum class Filter { Nearest, Linear };
// None: level 0 only (the texture behaves as one without mips; lambda still chooses between
// magFilter and minFilter).
enum class MipmapMode { None, Nearest, Linear };
enum class Wrap { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder, MirrorClampToEdge };

struct SamplerState {
    Filter magFilter = Filter::Linear, minFilter = Filter::Linear;
    MipmapMode mipmapMode = MipmapMode::Linear;
    Wrap wrapU = Wrap::Repeat, wrapV = Wrap::Repeat, wrapW = Wrap::Repeat;
    double lodBias = 0.0, minLod = 0.0, maxLod = 1000.0;
    glm::dvec4 border{0.0, 0.0, 0.0, 0.0};  // VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK
    // VkPhysicalDeviceLimits::maxSamplerLodBias (a device limit, kept here for convenience;
    // lavapipe reports 16): the bias is clamped to [-maxSamplerLodBias, maxSamplerLodBias].
    double maxSamplerLodBias = 16.0;
};

// One mip level, texels as linear double RGBA (the caller decodes sRGB first); index
// x + width * (y + height * z): x fastest, then y, then z.
struct TextureLevel {
    int width = 1, height = 1, depth = 1;
    std::vector<glm::dvec4> texels;
    const glm::dvec4& at(int x, int y, int z = 0) const {
        return texels[size_t(x) + size_t(width) * (size_t(y) + size_t(height) * size_t(z))];
    }
    glm::dvec4& at(int x, int y, int z = 0) {
        return texels[size_t(x) + size_t(width) * (size_t(y) + size_t(height) * size_t(z))];
    }
};

// A texture with its mip chain; levels[0] is the base level (baseMipLevel), q = levels.size()-1.
// Preconditions: at least one level, texels.size() == width * height * depth on every level;
// Image2D levels have depth 1; Cube levels are square with depth 6 (face = z, in the spec's
// layer order +X, -X, +Y, -Y, +Z, -Z).
struct Texture {
    enum class Kind { Image2D, Image3D, Cube } kind = Kind::Image2D;
    std::vector<TextureLevel> levels;
};

// A mip chain by the box rule: level n+1 has size max(1, floor(size_n / 2)) per axis (the spec's
// "Image Mip Level Sizing"; cube faces keep depth 6, 2D keeps depth 1), and each of its texels is
// the area-weighted mean of the level-n texels its footprint covers (an exact box filter: for
// even sizes the 2x2(x2) mean; for an odd size 2k+1 -> k, each output texel covers 2 + 1/k input
// texels, the partly covered ones weighted by the covered fraction). This is NOT the GPU's rule
// (vkCmdBlitImage with linear filtering, which samples the level above bilinearly at the scaled
// texel centres); a test that compares with the GPU must read the GPU's levels back.
Texture makeMipChain(TextureLevel level0, Texture::Kind kind);

// Vulkan "Wrapping Operation" on an integer texel index, for a level dimension `size` >= 1:
//   repeat:                i mod size                              (mod rounds towards -inf)
//   mirrored repeat:       (size - 1) - mirror((i mod 2size) - size)
//   clamp to edge:         clamp(i, 0, size - 1)
//   clamp to border:       clamp(i, -1, size)     (-1 and size are border texels)
//   mirror clamp to edge:  clamp(mirror(i), 0, size - 1)
// with mirror(n) = n for n >= 0, else -(1 + n).
int wrapIndex(Wrap mode, int i, int size);

// LOD parameter from the base level's size and the derivatives of the normalized coordinates
// ("Scale Factor Operation", "LOD Operation"):
//   m_ux = |ds/dx| * w_base, m_vx = |dt/dx| * h_base, m_wx = |dr/dx| * d_base (r only for 3D),
//   likewise m_uy...; rho_x = |(m_ux, m_vx, m_wx)|, rho_y = |(m_uy, m_vy, m_wy)| (the exact
//   length, which lavapipe uses by default); rho_max = max(rho_x, rho_y);
//   lambda_base = log2(rho_max); lambda' = lambda_base + clamp(lodBias, -maxSamplerLodBias,
//   maxSamplerLodBias); lambda = lambda' clamped to [minLod, maxLod] (finalLod below).
// For Kind::Cube the derivatives are those of the face coordinates (ds_face, dt_face, unused):
// sampleGrad converts direction derivatives with cubeFaceDerivatives first.
// Zero derivatives give lambda_base = -inf, hence lambda = minLod.
double computeLod(const Texture& t, const SamplerState& s, glm::dvec3 dUVWdx, glm::dvec3 dUVWdy);

// lambda' -> lambda: adds the clamped sampler bias and clamps to [minLod, maxLod] (minLod wins
// if minLod > maxLod, where the spec leaves lambda undefined). For a textureLod(lod) call,
// lambda = finalLod(s, lod).
double finalLod(const SamplerState& s, double lambdaBase);

// The spec's admissible interval for lambda from the same derivatives: each scale factor may be
// any f_x with max(m_ux, m_vx, m_wx) <= f_x <= bound, where bound is
//   RhoBound::Spec: sqrt(2) * (m_ux + m_vx + m_wx)  (Vulkan "Scale Factor Operation"), or
//   RhoBound::Cts:  m_ux + m_vx + m_wx              (the CTS's computeLodBoundsFromDerivates, the
//                   older GL bound; it contains the exact length that lavapipe uses)
// and likewise f_y; rho_max ranges over [max(lo_x, lo_y), max(hi_x, hi_y)]. Returns the interval
// of lambda after bias and clamping (finalLod of both ends). For axis-aligned derivatives the Cts
// interval is exactly [computeLod, computeLod] and the Spec one [computeLod, computeLod + 0.5].
// The result is not widened by mipmapPrecisionBits (see widenLodRange in lookup_verifier.h).
enum class RhoBound { Spec, Cts };
std::pair<double, double> lodInterval(const Texture& t, const SamplerState& s, glm::dvec3 dUVWdx,
                                      glm::dvec3 dUVWdy, RhoBound bound = RhoBound::Spec);

// One lookup at normalized coordinates (s, t, r) (2D ignores r; cube: a direction vector) with
// the final LOD lambda (after bias and clamping, as computeLod returns it):
//  - lambda <= 0: magnified, magFilter; else minified, minFilter ("Texel Filtering").
//  - level: d' = clamp(lambda, 0, q); MipmapMode::Nearest: d = ceil(d' + 0.5) - 1 (the spec's
//    preferred nearest(d'), so 0.5 -> 0 and 1.5 -> 1); Linear: d_hi = floor(d'),
//    d_lo = min(d_hi + 1, q), result (1 - delta) * tau[d_hi] + delta * tau[d_lo] with
//    delta = d' - d_hi; None: level 0.
//  - nearest: i = floor(s * w_level), wrapped; linear: i0 = floor(s * w_level - 0.5),
//    alpha = frac(s * w_level - 0.5), i1 = i0 + 1, each wrapped separately, border texels replaced.
//  - cube: face by the major axis (ties: z wins over y and x, y over x, the spec's recommended
//    rule), s_face = 0.5 * s_c / |r_c| + 0.5, t_face likewise; nearest clamps to the face's edge;
//    linear reads texels beyond an edge from the adjacent face and replaces a texel beyond a
//    corner by the mean of the three texels adjacent to the corner. A zero direction samples the
//    centre of +Z.
glm::dvec4 sampleLod(const Texture& t, const SamplerState& s, glm::dvec3 coord, double lambda);
// computeLod (with the cube derivative transformation for cubes) + sampleLod.
glm::dvec4 sampleGrad(const Texture& t, const SamplerState& s, glm::dvec3 coord, glm::dvec3 dx,
                      glm::dvec3 dy);

// One level filtered at normalized (s, t, r) with one filter (the per-level step of sampleLod).
glm::dvec4 sampleLevel(const Texture& t, const SamplerState& s, int level, Filter filter,
                       glm::dvec3 coord);

// The texel (i, j, k) of a level as filtering within that level reads it: Image2D/Image3D: each
// index wrapped by the sampler's mode (k unused for 2D), border texels replaced by s.border;
// Cube (k = face): Nearest clamps i and j to the face, Linear applies cubeTexel's edge handling.
glm::dvec4 texelForFilter(const Texture& t, const SamplerState& s, int level, Filter filter,
                          int64_t i, int64_t j, int64_t k);

// "Cube Map Face Selection" and "Cube Map Coordinate Transformation".
struct CubeFaceCoord {
    int face = 4;             // layer number: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z
    double s = 0.5, t = 0.5;  // s_face, t_face
};
CubeFaceCoord cubeFace(glm::dvec3 dir);
// Face coordinates of `dir` projected onto a given face (s_c / |r_c| of that face's axes), even
// where that face is not the major axis (the verifier uses it for faces a perturbed direction can
// select). dir's component on that face's axis must be nonzero.
CubeFaceCoord cubeFaceCoordOn(int face, glm::dvec3 dir);
// "Cube Map Derivative Transformation": (ds_face/dx, dt_face/dx, 0) from dDir = d(dir)/dx:
//   d s_face = 0.5 * (|r_c| * d s_c - s_c * d|r_c|) / r_c^2, likewise t_face.
glm::dvec3 cubeFaceDerivatives(glm::dvec3 dir, glm::dvec3 dDir);

// A texel of a cube level by integer face coordinates that may lie one texel beyond the face
// ("Cube Map Edge Handling"): inside -> the texel; beyond one edge -> the adjacent texel of the
// neighbouring face; beyond a corner -> the mean of the three texels adjacent to the corner.
glm::dvec4 cubeTexel(const TextureLevel& level, int face, int i, int j);

// The lecture's written-out formulas, for the expectations of the "texelFetch" GPU path.
//   nearest: "remove the integer portion": u_f = u - floor(u) (floor, not trunc, so negative u
//   wrap correctly), i = min(floor(u_f * w), w - 1). The min() guards u_f rounding up to 1.0
//   (u = -1e-30 gives u_f = 1.0 in double; fract(-1e-9) = 1.0 in float). With it every u gives an
//   index in [0, w-1], and the index equals Vulkan nearest + repeat (floor(u * w) mod w) for
//   u = 1.0 (-> 0: the repeat-consistent choice; clamping u * w instead, as a naive
//   min(floor(u * w), w - 1) does, would give w - 1 and break tex(u) == tex(u + 1)), -0.0 (-> 0),
//   nextafter(1, 0) and tiny negative u (-> w - 1), and integers (-> 0).
//   bilinear: x = u_f * w - 0.5, i0 = floor(x), a = x - i0, i1 = i0 + 1, both wrapped with
//   repeat; likewise in v. This is Vulkan's linear filter with repeat (texel centres at
//   i + 0.5); it differs from sampleLevel(Linear, Repeat) only by the rounding of u_f.
//   The slide's formula without the -0.5 (x = u_f * w) puts texel centres at integer x, i.e.
//   shifts the image by half a texel against Vulkan: NOT implemented, by design.
//   trilinear: bilinear at levels floor(lambda) and floor(lambda) + 1 (clamped to the last
//   level; lambda clamped to [0, q]) blended by frac(lambda).
int lectureNearestIndex(double u, int w);
int lectureNearestIndexFloat(float u, int w);  // the same in float, as the GLSL computes it
glm::dvec4 lectureNearest(const TextureLevel& level, double u, double v);
glm::dvec4 lectureBilinear(const TextureLevel& level, double u, double v);
glm::dvec4 lectureTrilinear(const Texture& t, double u, double v, double lambda);

}  // namespace texmap::reference
