// GPU-visible structs, written once and included by both C++ (engine/gpu) and GLSL (shaders/).
// Only vec4, uvec4 and mat4 members are used, so std140 and std430 give the same layout and the
// C++ side needs no padding rules; engine/gpu/gpu_types.cpp static_asserts the sizes.
#ifndef TEXMAP_GPU_TYPES_H
#define TEXMAP_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace texmap::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#define TEXMAP_CONST static constexpr uint32_t
#else
#define TEXMAP_CONST const uint
#endif

TEXMAP_CONST kMaxLights = 8u;

// Specialization constant 0 of the surface shader for stripes (materials/stripes.glsl).
TEXMAP_CONST kStripesSmooth = 0u;
TEXMAP_CONST kStripesHard = 1u;
TEXMAP_CONST kStripesUniform = 2u;  // both colours equal: the pattern is left out

// Specialization constant 1 of the surface pipeline: the shading variant, a bit mask
// (engine/core/surface_options.h has the formulas).
TEXMAP_CONST kShadingBlinnPhong = 1u;  // Blinn-Phong specular beside Lambert's diffuse term
TEXMAP_CONST kShadingGouraud = 2u;     // lighting per vertex, interpolated (else per fragment)
TEXMAP_CONST kShadingBumpShift = 2u;   // bits 2-3: the bump source
TEXMAP_CONST kShadingBumpMask = 3u;
TEXMAP_CONST kBumpNone = 0u;
TEXMAP_CONST kBumpMap = 1u;     // a 2D texture of vectors in the tangent frame, added to N
TEXMAP_CONST kBumpHeight = 2u;  // a 2D height map's gradient (central differences)
TEXMAP_CONST kBumpNoise = 3u;   // the analytic gradient of the lecture's noise
// Bit 4: the material reflects the environment cube (reflectance > 0;
// shaders/common/reflection.glsl).
TEXMAP_CONST kShadingReflect = 16u;
// Bit 5: the material displaces its surface in the tessellation stages (core/surface_options.h,
// "displacement"; shaders/surface.tesc.glsl and surface.tese.glsl).
TEXMAP_CONST kShadingTessellated = 32u;

TEXMAP_CONST kLightDirectional = 0u;
TEXMAP_CONST kLightPoint = 1u;

// The surface pass's vertex input: one interleaved binding, these locations (C++: gpu::Vertex).
TEXMAP_CONST kAttributePosition = 0u;  // vec3
TEXMAP_CONST kAttributeNormal = 1u;    // vec3
TEXMAP_CONST kAttributeUv = 2u;        // vec2
TEXMAP_CONST kAttributeTangent = 3u;   // vec4: xyz tangent, w handedness (core/tangents.h)

// Descriptor bindings of set 0.
TEXMAP_CONST kBindingFrame = 0u;        // uniform FrameUniforms
TEXMAP_CONST kBindingMaterials = 1u;    // storage buffer MaterialParams[]
TEXMAP_CONST kBindingEnvironment = 2u;  // sampler2D, latitude-longitude environment
TEXMAP_CONST kBindingNoiseTables = 3u;  // uniform NoiseTablesGpu (scenes with noise materials)
// samplerCube: the environment cube map (only in scenes whose materials reflect; after the
// compute path's bindings 4-16).
TEXMAP_CONST kBindingEnvironmentCube = 17u;
// Set 1: the material's own texture (an image, a volume, or a baked noise field, sampled by the
// surface pass; the bake pass writes the baked field through the same binding).
TEXMAP_CONST kBindingMaterialTexture = 0u;
TEXMAP_CONST kBindingBakedField = kBindingMaterialTexture;
// Set 1: a bump source's texture (a vector map or a height map), whatever the kind.
TEXMAP_CONST kBindingBumpTexture = 1u;
// Set 1 of the surface pipelines: the drawn object's MaterialParams as a uniform buffer (one range
// of the surfaces feature's buffer per material; common/drawn_material.glsl).
TEXMAP_CONST kBindingMaterialUniform = 5u;
// Set 1 of the compute refinement (shaders/displace_refine.comp.glsl), beside the height map at
// kBindingBumpTexture: the base mesh's vertices, the refined vertices' sources (DisplaceSource)
// and the refined vertices it writes (both vertex arrays as 12 floats per gpu::Vertex).
TEXMAP_CONST kBindingRefineBase = 2u;
TEXMAP_CONST kBindingRefineSources = 3u;
TEXMAP_CONST kBindingRefineOut = 4u;

// Specialization constant 0 of the noise family (materials/noise.glsl, marble, wood, mottled):
// a bit mask.
TEXMAP_CONST kNoiseQuintic = 1u;  // weight 6t^5-15t^4+10t^3 instead of the lecture's Hermite
TEXMAP_CONST kNoiseBaked = 2u;    // sample the field baked into a 3D texture
// Specialization constant 0 of the image material (materials/image.glsl): bit 0 the lecture's
// lookup over texelFetch instead of the hardware sampler; bits 1-2 the mapping that makes the
// texture coordinate.
TEXMAP_CONST kImageLecture = 1u;
TEXMAP_CONST kImageMappingShift = 1u;
TEXMAP_CONST kMappingUv = 0u;           // the mesh's UVs
TEXMAP_CONST kMappingSpherical = 1u;    // the lecture's spherical mapping about the object's centre
TEXMAP_CONST kMappingCylindrical = 2u;  // around the object's z axis, v along it
TEXMAP_CONST kMappingPlanar = 3u;       // projected along z: u from x, v from y

// Specialization constant 0 of the glTF material (materials/gltf.glsl): bit 0 set when it samples
// a base-colour texture.
TEXMAP_CONST kGltfBaseColorTexture = 1u;

// MaterialParams.integers.y of the noise family: which fractal sum is the field.
TEXMAP_CONST kFieldNoise = 0u;
TEXMAP_CONST kFieldFbm = 1u;
TEXMAP_CONST kFieldTurbulence = 2u;

// One light, in view space (camera at the origin). Directional: `vector` is the direction the
// light travels (towards the scene). Point: `vector` is the position. `radiance.rgb` is colour
// times intensity.
struct Light {
    vec4 vector;    // xyz, w = kind (kLightDirectional or kLightPoint)
    vec4 radiance;  // rgb, w unused
};

// Geometry is drawn camera-relative: the host multiplies view * model in double and the GPU only
// sees view-space positions, so an object 1e6 units from the world origin keeps float32 precision.
struct FrameUniforms {
    mat4 projection;
    // World-space camera rays (as the CPU reference): for pixel-space (px, py) in a W x H image,
    // d = forward + (2 px / W - 1) right + (1 - 2 py / H) up, with right and up already scaled by
    // tan(fovY / 2) * aspect and tan(fovY / 2).
    vec4 cameraForward;
    vec4 cameraRight;
    vec4 cameraUp;
    vec4 viewport;     // xy = render target size in pixels
    vec4 ambient;      // rgb ambient irradiance, added to every light
    vec4 background;   // rgb linear background colour (when there is no environment image)
    vec4 environment;  // x = intensity of the environment image
    uvec4 counts;      // x = number of lights
    Light lights[kMaxLights];
};

// Material parameters. Each material kind documents its use of the slots in its GLSL file
// (shaders/materials/<kind>.glsl) and packs them in engine/core/materials/<kind>.cpp.
struct MaterialParams {
    vec4 colorA;  // linear RGB
    vec4 colorB;  // linear RGB
    vec4 colorC;  // linear RGB
    vec4 vectorA;
    vec4 vectorB;
    vec4 scalars;
    vec4 scalarsB;
    vec4 bakeOrigin;     // noise family, baked: q-space corner of the baked box
    vec4 bakeInvExtent;  // noise family, baked: 1 / q-space size of the box
    uvec4 integers;
    // The options every kind has (engine/core/surface_options.h, packSurfaceOptions), not packed
    // by the kinds: rgb = specular colour ks, w = shininess.
    vec4 surfaceSpecular;
    // x = bump strength, y = 1 for raw vectors (map), zw = uvScale (map, height) or z = the
    // noise's scale (noise).
    vec4 surfaceBump;
    vec4 surfaceBumpOffset;  // xyz: the noise's offset, reduced mod 256
    // x = reflectance k (colour = (1 - k) lit + k environment), y = roughness (the cube's LOD is
    // roughness * (levels - 1)); zero where the material reflects nothing.
    vec4 surfaceReflect;
    // x = displacement amount a (P = p + a h n), y = the level (core/displacement.h's
    // displacementLevel, already clamped to [1, 64]); zero where the material does not displace.
    vec4 surfaceDisplace;
};

// The lecture's noise tables (engine/core/noise_tables.h): G as float, P packed four to a uvec4
// (std140 pads a uint array to 16 bytes per element).
struct NoiseTablesGpu {
    vec4 gradients[256];
    // xyz = G[P[n]]: the last two lookups of G[phi(i + phi(j + phi(k)))] folded into one, the
    // same values from fewer gathers (14 table reads a sample instead of 22); w = P[n] as a float.
    vec4 permutedGradients[256];
    uvec4 permutation[64];       // P[i] = permutation[i >> 2][i & 3]
    uvec4 permutationWide[256];  // P[i] = permutationWide[i].x (one scalar per 16-byte slot)
    vec4 turbulenceMean;         // x = mean |n| with Hermite weights, y = with quintic weights
};

// One vertex of a compute-refined mesh (core/displacement.h, RefinedVertex): the weights of
// three base vertices.
struct DisplaceSource {
    uvec4 base;    // xyz the base vertex indices
    vec4 weights;  // xyz their barycentric weights
};

// Per draw, as push constants: 128 bytes, the minimum maxPushConstantsSize every device has.
struct ObjectConstants {
    mat4 modelView;         // object to view space (view * model, computed in double)
    vec4 normalColumns[3];  // columns of the inverse transpose of modelView's 3x3 part
    uvec4 indices;          // x = material index into the MaterialParams array
};

#ifdef __cplusplus
// One vertex of a surface mesh as the vertex stage reads it (the locations above); not a
// std140/std430 block, so the vec3 members pack tightly (48 bytes).
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 tangent;  // xyz unit tangent, w = +-1 handedness (core/tangents.h)
};
#endif

// Probes for the tests and benchmarks (engine/gpu/noise_probe.h, texture_probe.h).
struct NoiseProbeConstants {  // push constants of shaders/noise_probe.comp.glsl
    uvec4 size;               // x = count (points) or nx, y = ny
    vec4 params;              // x = spacing, y = z
};
struct TextureProbeLookup {  // one lookup of shaders/texture_probe.comp.glsl
    vec4 coord;              // xyz, w = explicit LOD (or the level, for the lecture's lookups)
    vec4 dx;                 // d coord / dx (textureGrad)
    vec4 dy;
};
struct TextureProbeConstants {  // push constants of shaders/texture_probe.comp.glsl
    uvec4 counts;               // x = lookups, y = mip levels of the 2D texture
};

// The environment cube's build passes (engine/gpu/environment_cube.h): set 1 of the panorama
// conversion and of the mip passes (compute, kCubeGroupSize^2 texels of one face a workgroup).
TEXMAP_CONST kBindingCubeTarget = 0u;  // storage image2DArray rgba32f: the level written, 6 layers
TEXMAP_CONST kBindingCubeSource = 1u;  // storage image2DArray rgba32f: the level above (mips)
TEXMAP_CONST kCubeGroupSize = 8u;
struct CubeBuildConstants {  // push constants of shaders/cube_*.comp.glsl
    uvec4 size;              // x = face size of the level written, y = that level
};
// The cube probe (engine/gpu/cube_probe.h): textureLod of a cube map at directions (coord.xyz,
// coord.w = LOD), with TextureProbeLookup and TextureProbeConstants.

// The compute path (engine/gpu/features/ray_cast.h, wavefront_shade.h, compute_output.h): its
// set-0 bindings, after the ones both paths have.
TEXMAP_CONST kBindingRayFrame = 4u;      // uniform RayFrame
TEXMAP_CONST kBindingRayInstances = 5u;  // storage RayInstance[], in the top tree's leaf order
TEXMAP_CONST kBindingRayTopNodes = 6u;   // storage RayBvhNode[]: the tree over the instances
TEXMAP_CONST kBindingRayMeshNodes = 7u;  // storage RayBvhNode[]: every mesh's tree, one array
TEXMAP_CONST kBindingRayTriangles = 8u;  // storage RayTriangle[], in the mesh trees' leaf order
TEXMAP_CONST kBindingRayTriangleShading = 9u;  // storage RayTriangleShading[], the same order
TEXMAP_CONST kBindingHitRecords = 10u;         // storage HitRecord[], one per pixel of a band
TEXMAP_CONST kBindingShadeQueues = 11u;        // storage uint[]: per queue, the band's pixel slots
TEXMAP_CONST kBindingShadeQueueCounts = 12u;   // storage ShadeQueueCount[], also dispatch-indirect
TEXMAP_CONST kBindingComputeFrame = 13u;       // storage image rgba32f: the frame being shaded
// storage RayTriangleTangents[], the same order; only where a bumped material uses a triangle
// mesh (RayInstance.shading.z), else one empty entry.
TEXMAP_CONST kBindingRayTriangleTangents = 16u;
// RayInstance.geometry.x: what the instance's ray test is.
TEXMAP_CONST kShapeTriangles = 0u;  // its mesh's tree (watertight triangles)
TEXMAP_CONST kShapeSphere = 1u;     // the unit sphere, exactly (core/mesh.h, MeshShape)
TEXMAP_CONST kShapePlane = 2u;      // the square [-1,1]^2 at y = 0, exactly
// Queue 0 holds the misses (the background); queue 1 + i the hits of the i-th shaded material.
TEXMAP_CONST kMissQueue = 0u;
TEXMAP_CONST kRayCastGroupSize = 8u;  // the ray-cast pass: 8 x 8 pixels a workgroup
TEXMAP_CONST kShadeGroupSize = 64u;   // the shade and miss passes: 64 queue entries a workgroup
TEXMAP_CONST kRayStackSize = 64u;     // traversal stack entries (bvh_build.h bounds the depth)

// Per frame: the camera in view space (the eye at the origin looking down -z). The ray through
// image point (px, py) of a W x H target is ((2 px / W - 1) x, (1 - 2 py / H) y, -1), the
// README's camera definition turned into view space; its parameter t is the view-space depth.
struct RayFrame {
    vec4 camera;   // x = tan(fovY / 2) * W / H, y = tan(fovY / 2), z = near, w = far
    uvec4 sizes;   // x = W, y = H, z = instances, w = band capacity (pixels)
    uvec4 queues;  // x = queue count (1 + shaded materials)
};

// One object of the scene as the rays see it, placed in view space for this frame (computed in
// double on the host, so a far-away object keeps its precision near the camera).
struct RayInstance {
    mat4 objectToView;
    mat4 viewToObject;
    vec4 normalColumns[3];  // columns of the inverse transpose of objectToView's 3x3 part
    vec4 boundsMin;         // xyz: the object's view-space box, padded outward
    vec4 boundsMax;
    uvec4 geometry;  // x = shape (kShape*), y = root of its mesh tree, z = scene object
    // x = material, y = shade queue, z = 1 when the mesh's tangents are in
    // RayTriangleTangents (a bumped material on a triangle mesh)
    uvec4 shading;
};

// A node of a bounding-volume hierarchy (core/bvh_build.h): an interior node (links.y == 0) has
// its children at links.x and links.x + 1; a leaf holds links.y primitives from links.x.
struct RayBvhNode {
    vec4 boundsMin;  // xyz
    vec4 boundsMax;
    uvec4 links;
};

// A triangle's corners in object space (what the intersection reads), and what shading reads.
struct RayTriangle {
    vec4 p0, p1, p2;  // xyz
};
struct RayTriangleShading {
    vec4 n0, n1, n2;  // xyz: the corners' normals; w: their u
    vec4 v;           // xyz: the corners' v
};
// The corners' tangent frames (core/tangents.h): xyz the tangent, w = +-1 the handedness.
struct RayTriangleTangents {
    vec4 t0, t1, t2;
};

// What the ray-cast pass found at one pixel of a band, everything a material needs (the GLSL
// SurfacePoint, shaders/common/surface_point.glsl), derivatives from ray differentials.
struct HitRecord {
    vec4 objectPosition;   // xyz; w = uv.x
    vec4 dPdx;             // xyz: object-space change for one pixel step in x; w = uv.y
    vec4 dPdy;             // xyz
    vec4 dUV;              // xy = d uv / dx, zw = d uv / dy
    vec4 viewPosition;     // xyz
    vec4 normal;           // xyz: the interpolated (or exact) normal in view space, not unit
    vec4 geometricNormal;  // xyz: unit, view space, facing the viewer
    // xyz: the tangent (direction of increasing u) in view space, not unit; w = +-1 the
    // handedness (bitangent = w n x t); zero where the material has no bump
    vec4 tangent;
    vec4 barycentric;  // xy: the weights of the triangle's corners 1 and 2 (triangle meshes)
    // x = scene object, y = material, z = instance (rayInstances), w = triangle (rayTriangles;
    // triangle meshes only)
    uvec4 ids;
};

// One shade queue's length and the indirect dispatch over it (VkDispatchIndirectCommand).
struct ShadeQueueCount {
    uvec4 dispatch;  // xyz = workgroups (x grows as entries arrive), w = entries
};

// The ray probe (engine/gpu/ray_probe.h, shaders/ray_probe.comp.glsl): given rays through the
// compute path's scene traversal, in its set 0 beside the geometry bindings.
TEXMAP_CONST kBindingProbeRays = 14u;  // storage RayProbeRay[]
TEXMAP_CONST kBindingProbeHits = 15u;  // storage RayProbeHit[]
struct RayProbeRay {
    vec4 origin;     // xyz (the scene's view space); w = tMin
    vec4 direction;  // xyz; w = tMax
};
struct RayProbeHit {
    vec4 hit;   // x = t, yz = the barycentric weights of corners 1 and 2
    uvec4 ids;  // x = 1 for a hit, y = scene object, z = triangle in its tree's leaf order
};
struct RayProbeConstants {  // push constants
    uvec4 counts;           // x = rays, y = instances
};

#ifdef __cplusplus
}  // namespace texmap::gpu
#endif
#undef TEXMAP_CONST
#endif
