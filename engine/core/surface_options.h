// Options every material kind has, read once from the material's JSON before the kind parses the
// rest (scene.cpp, parseMaterial), so that no kind's file names them:
//
//   "lighting":  "lambert" (default) | "blinn-phong", with "specular" (a colour, default
//                [0.04, 0.04, 0.04]) and "shininess" (> 0, default 32)
//   "shading":   "phong" (per fragment, default) | "gouraud" (per vertex)
//   "bump":      {"source": "map" | "height" | "noise" | "none", "strength": s (default 1), ...}
//                map:    "file" (a 2D image of vectors in the tangent frame), "encoding"
//                        "signed" (default: v = 2c - 1, for 8-bit files) | "raw" (v = c, for
//                        float files), "uvScale" [su, sv]
//                height: "file" (a 2D height map, its red channel), "uvScale" [su, sv]
//                noise:  "scale" (default 1), "offset" [x, y, z] (default 0): the lecture's
//                        noise n(q) at q = scale p + offset as the height
//   "reflectance": k in [0, 1] (default 0): the share of the environment mirrored in the surface
//   "roughness":   r in [0, 1] (default 0): the environment cube's mip level r (levels - 1)
//   "displacement": {"amount": a (object-space units, default 0.1), "level": L (default 16),
//                "method": "tessellation" (default) | "compute"}: needs a bump of source
//                "height" or "noise", whose height field it moves the surface by
//
// Displacement mapping (the GPU's shaders/common/displacement.glsl and the reference's
// engine/reference/displacement.h are each written from this): every triangle of the mesh is
// refined at level displacementLevel(L) (core/displacement.h: the Vulkan spec's triangle
// tessellation with equal spacing, all levels L; NaN, 0 and levels above 64 clamped). A refined
// vertex at barycentric weights b of the corners (p_i, n_i, uv_i, t_i) has
//   p = sum b_i p_i, uv = sum b_i uv_i, t = sum b_i t_i, n = normalize(sum b_i n_i)
//   (|sum b_i n_i|^2 < 1e-12: no direction, so the vertex does not move, n = 0)
//   h = the bump's height: "height": the red channel at st = uvScale uv (the lecture's bilinear
//       lookup at level 0, as the bump reads it); "noise": n(scale p + offset)
//   P = p + a h n
// and the refined triangles are shaded as any mesh's, their normal n bumped by the material's
// bump (the same height field: displacement moves the silhouette, the bump the shading). A vertex
// shared by triangles (one index, or an edge's point, which both triangles take from the edge's
// lower-index end) has one position: no cracks. "tessellation" refines in the tessellation
// stages (a pipeline variant); "compute" refines once, before the first frame, into a vertex and
// index buffer (shaders/displace_refine.comp.glsl), which the surface pass draws as a mesh.
//
// Environment mapping (reflectance k > 0; the GPU's shaders/common/reflection.glsl and the
// reference's engine/reference/environment_cube.h are each written from this), in one space, n
// the shading normal (bumped, when there is a bump), g the geometric normal turned towards the
// eye, v the unit vector towards the eye:
//   R = reflect(-v, n) = 2 (n.v) n - v
//   if R.g < 0 (R points below the surface: grazing views, bumped normals) it is mirrored above
//   the surface's plane: R = R - 2 (R.g) g (unit still, now R.g >= 0);
//   E = intensity * cube(R) at LOD roughness * (levels - 1) (textureLod; the cube made from the
//   panorama, environment.cube in the scene)
//   colour = (1 - k) * (albedo * D + S) + k * E
// A reflecting material is seen in the cube's faces without its reflection (one bounce).
//
// The formulas (the GPU's shaders/common/lighting.glsl and bump.glsl, and the CPU reference's
// engine/reference/lighting.h and bump.h, are each written from these):
//
// Lighting, in one space (view space on the GPU, world space in the reference), n the shading
// normal, v the unit vector towards the eye, for each light L (unit, towards the light) and E
// (its irradiance at normal incidence: radiance, or radiance / r^2 for a point light):
//   diffuse irradiance  D = ambient + sum max(0, n.L) E
//   specular radiance   S = sum ks (shininess + 8) / 8 * max(0, n.h)^shininess max(0, n.L) E,
//                       h = normalize(L + v)   (blinn-phong only; 0 for lambert)
//   colour              = albedo * D + S
// (s + 8) / (8 pi) is the usual energy normalisation of the Blinn-Phong lobe (Akenine-Moeller et
// al., Real-Time Rendering, 4th ed., eq. 9.37's (s + 8)/(8 pi) form; F. Giesen, "The Blinn-Phong
// normalization zoo", 2009): with it the lobe's cosine-weighted integral is about ks for every
// shininess, so a sharper highlight is brighter but not more energetic. The diffuse term here is
// albedo * E cos (texmap's Lambert, without the 1/pi of albedo/pi), so the specular term drops
// the same pi: both are pi times the outgoing radiance.
// Phong shading evaluates D and S per fragment with the interpolated (and bumped) normal. Gouraud
// evaluates D and S per vertex, from the vertex's own normal and position, and interpolates
// them (perspective-correct, i.e. barycentrically on the triangle); the fragment multiplies the
// albedo in: colour = albedo * interpolated D + interpolated S. Bump mapping needs per-fragment
// shading (Gouraud lights the vertices, where there is no bump), so "gouraud" with a bump is an
// error.
//
// Bump mapping changes only the shading normal N (unit, the normal the material returned), with
// the tangent frame T, B (unit, T perpendicular to N, B = w N x T) and the geometric normal g
// turned to N's side (g_out = g.N < 0 ? -g : g):
//   map:    v = vx T + vy B + vz N from the texel vector (vx, vy, vz), n' = N + s v
//   height: h(st) the red channel, st = uvScale * uv; central differences one texel apart,
//           h_u = (h(st + (1/w, 0)) - h(st - (1/w, 0))) / (2/w), h_v likewise with 1/h;
//           n' = N - s (h_u T + h_v B)
//   noise:  G = the gradient of n(scale p + offset) in the shading space (scale times the normal
//           matrix times the analytic object-space gradient of the noise); n' = N - s (G - (G.N) N)
// then, for every source:
//   - n' exactly equal to N (s = 0, or a zero vector) is returned as N itself, unrenormalised, so
//     that strength 0 is bit-identical to no bump;
//   - |n'|^2 < 1e-12 (normalize of a zero vector is undefined): the result is g_out. The
//     threshold is |n'| < 1e-6, about 8 float ulps of 1: N + s v cancelling to that length has
//     no direction left but rounding (a mix of equal texels may round by an ulp), so both
//     renderers must take the fallback, not normalise the rounding;
//   - else n = n' / |n'|, and if n.g_out < 0 (the bumped normal points below the surface) it is
//     mirrored in the surface's plane: n = n - 2 (n.g_out) g_out (still unit, now n.g_out >= 0).
// The maps are read at level 0 with the lecture's bilinear lookup over texelFetch (Vulkan's texel
// centres at +0.5, REPEAT wrap; shaders/common/lecture_sampling.glsl), not the hardware sampler:
// its weights are exact in float, so the reference's double-precision lookup differs by float
// rounding only. A minified bump map therefore aliases (no mip level is chosen).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "../../shaders/shared/gpu_types.h"
#include "json_reader.h"
#include "result.h"

namespace texmap {

enum class LightingModel { Lambert, BlinnPhong };
enum class ShadingRate { PerFragment, PerVertex };  // "phong", "gouraud"
enum class BumpSource { None, Map, Height, Noise };

struct BumpOptions {
    BumpSource source = BumpSource::None;
    std::string file;  // map, height: the image (path resolved against the scene file)
    double strength = 1.0;
    bool rawVectors = false;  // map: the texel is the vector as stored (else 2c - 1)
    glm::dvec2 uvScale{1.0};  // map, height: st = uvScale * uv
    double scale = 1.0;       // noise: q = scale * p + offset
    glm::dvec3 offset{0.0};   // noise
};

enum class DisplacementMethod { Tessellation, Compute };

struct DisplacementOptions {
    bool enabled = false;
    double amount = 0.1;  // a, object-space units per unit of height
    double level = 16.0;  // as requested; displacementLevel() gives the one used
    DisplacementMethod method = DisplacementMethod::Tessellation;
};

struct SurfaceOptions {
    LightingModel lighting = LightingModel::Lambert;
    glm::dvec3 specular{0.04};  // ks, linear RGB (blinn-phong)
    double shininess = 32.0;    // blinn-phong
    ShadingRate shading = ShadingRate::PerFragment;
    BumpOptions bump;
    double reflectance = 0.0;  // k in [0, 1]: colour = (1 - k) lit + k environment
    double roughness = 0.0;    // [0, 1]: the environment cube's LOD roughness * (levels - 1)
    DisplacementOptions displacement;
};

// The keys parseSurfaceOptions reads; withoutSurfaceKeys removes them for the kind's parse.
extern const char* const kSurfaceOptionKeys[8];

// Reads the surface options of a material object (any other key is left for the kind).
Result<SurfaceOptions> parseSurfaceOptions(const JsonReader& material);
// A copy of the material object without the surface keys.
nlohmann::json withoutSurfaceKeys(const nlohmann::json& material);

// Specialization constant 1 of the surface pipeline (gpu_types.h, kShading*): the lighting model,
// Gouraud or Phong, and the bump source.
uint32_t shadingVariant(const SurfaceOptions& options);
std::string shadingVariantName(uint32_t variant);
// The defines a shading variant's fragment stage needs besides the constant (its descriptor
// interface: the bump texture, or the noise tables).
std::map<std::string, std::string> shadingDefines(uint32_t variant);

// Every option, exactly (doubles to 17 digits): for keys that tell whether a material changed.
std::string surfaceOptionsKey(const SurfaceOptions& options);

// Writes the surface slots of MaterialParams (surfaceSpecular, surfaceBump, surfaceBumpOffset,
// surfaceReflect, surfaceDisplace).
// The noise offset is reduced mod 256 in double (the noise's period), as the noise materials do.
void packSurfaceOptions(const SurfaceOptions& options, gpu::MaterialParams& params);

}  // namespace texmap
