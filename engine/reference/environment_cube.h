// The reference's environment mapping (core/surface_options.h has the formulas; the GPU's
// shaders/common/reflection.glsl, cube_face.glsl and cube_from_panorama.comp.glsl are written
// from the same definitions, not ported from here): the cube map made from a latitude-longitude
// panorama in double precision, its bounds for the comparison, and the reflected direction.
//
// The cube (level 0): texel (i, j) of face f holds the panorama's bilinear value (u repeating,
// v clamped: sampleLatLong) at the lat-long coordinates of the direction through the texel's
// centre, s = (i + 0.5) / size, t = (j + 0.5) / size, by the spec's face table ("Cube Map Face
// Selection and Transformations") inverted. Levels 1.. by the 2x2 box mean (makeMipChain; the
// sizes are powers of two). Looked up with sampleLod (linear, linear between levels; seamless
// edges and corners averaged from three faces).
#pragma once

#include <glm/glm.hpp>

#include "core/frame.h"
#include "core/result.h"
#include "core/scene.h"
#include "lookup_verifier.h"
#include "sampler.h"

namespace texmap::reference {

// The direction that the spec's table maps to face coordinates (s, t) of `face` (layer order
// +X, -X, +Y, -Y, +Z, -Z), with |r_c| = 1: a = 2 s - 1 = s_c / |r_c|, b = 2 t - 1:
//   +X (1, -b, -a)   -X (-1, -b, a)   +Y (a, 1, b)   -Y (a, -1, -b)   +Z (a, -b, 1)   -Z (-a, -b,
//   -1)
glm::dvec3 cubeFaceDirection(int face, double s, double t);
// Through the centre of texel (i, j) of a face `size` texels wide.
glm::dvec3 cubeTexelDirection(int face, int i, int j, int size);

// The panorama as a 2D texture (linear RGBA, one level) and the environment's sampler for it:
// linear, u repeating, v clamped (the background's lookup).
Texture panoramaTexture(const Frame& panorama);
SamplerState panoramaSampler();
// The sampler of the cube: linear, linear between levels.
SamplerState cubeSampler();

// The cube with its full mip chain (levels of size, size / 2, ... 1), as the definition above.
Texture cubeFromPanorama(const Frame& panorama, int size, int threads = 0);

// What the GPU may hold in each texel of its cube: the per-channel range of the panorama lookup
// under the device's precision (lookup_verifier.h legalRange, with `precision`: its
// absoluteCoordError the shader's atan/acos error), one cube of the lows and one of the highs,
// each with the box mip chain (a mean is monotone in its texels, so the GPU's level n lies
// between the two cubes' level n).
struct CubeBounds {
    Texture low, high;
};
CubeBounds cubeBoundsFromPanorama(const Frame& panorama, int size, const LookupPrecision& precision,
                                  int threads = 0);

// Source "surroundings" (core/environment_faces.h): the six faces rendered by the reference from
// the cube's centre (`options` sets the threads, the environment image and the bounds), each
// face's image mirrored into the cube's texels (texel (i, j) = pixel (size - 1 - i, j)); `value`
// the rendered colours, `bounds` their lower/upper (the frames' position and texture rules, as the
// GPU's face renders are held to them), each with the box mip chain.
struct SurroundingsCube {
    Texture value;
    CubeBounds bounds;
};
struct Options;
Result<SurroundingsCube> cubeFromSurroundings(const Scene& scene, const Options& options);

// The legal range of a cube lookup at `direction` over the LOD range, given the texel bounds:
// [low of the lookup over `bounds.low`, high of the lookup over `bounds.high`] (filtering weights
// are non-negative and sum to 1, so the result is monotone in the texels).
std::pair<glm::dvec3, glm::dvec3> cubeLookupRange(const CubeBounds& bounds, glm::dvec3 direction,
                                                  std::pair<double, double> lodRange,
                                                  const LookupPrecision& precision);

// R = reflect(-v, n) = 2 (n.v) n - v; if R.g < 0 (below the surface), R - 2 (R.g) g.
// v: unit, towards the eye; n: unit shading normal; g: unit geometric normal facing the eye.
glm::dvec3 reflectionDirection(glm::dvec3 toEye, glm::dvec3 normal, glm::dvec3 geometricNormal);

}  // namespace texmap::reference
