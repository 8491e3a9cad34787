// The CPU reference's displacement mapping, in double precision, written from the formula in
// engine/core/surface_options.h ("Displacement mapping"): the mesh refined by core's pattern
// (core/displacement.h, the connectivity both renderers share), each refined vertex interpolated
// from its base vertices and moved along its normal by the bump's height, P = p + a h n. The
// reference then ray-casts the refined triangles like any mesh's.
#pragma once

#include <memory>

#include "core/mesh.h"
#include "core/noise_tables.h"
#include "core/surface_options.h"
#include "sampler.h"

namespace texmap::reference {

// h at a base point: the height map's red channel at st = uvScale uv (bilinear at level 0,
// REPEAT, the lecture's lookup: bilinearRepeat in bump.h), or n(scale p + offset) with the
// lecture's Hermite weights. 0 where the source's input is missing.
double displacementHeight(const BumpOptions& bump, const Texture* heightMap,
                          const NoiseTables* noise, const glm::dvec2& uv, const glm::dvec3& p);

// The refined, displaced mesh of `mesh` under `options` (displacement.enabled), with per-vertex
// tangents (interpolated, handedness the sign of the interpolated w) and each refined triangle in
// its base triangle's crease group. `mesh` must have tangents (core/tangents.h's meshTangents)
// when a bump reads them; they are taken from `baseTangents`.
std::shared_ptr<const Mesh> displacedMesh(const Mesh& mesh,
                                          const std::vector<glm::vec4>& baseTangents,
                                          const SurfaceOptions& options, const Texture* heightMap,
                                          const NoiseTables* noise);

}  // namespace texmap::reference
