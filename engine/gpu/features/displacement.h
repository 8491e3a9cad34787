// The displacement feature: the compute refinement of displaced materials ("displacement" with
// "method": "compute", core/surface_options.h). For each mesh such a material is drawn on it
// builds the refined connectivity on the host (core/displacement.h), and, in the renderer's
// preparation submission, one compute pass (shaders/displace_refine.comp.glsl) writes the
// displaced vertices. The surface pass then draws the refined mesh in the base mesh's place.
// Materials displaced in the tessellation stages need nothing from it (their pipeline variant is
// the surfaces feature's).
#pragma once

#include <map>
#include <utility>

#include "meshes.h"
#include "render_feature.h"

namespace texmap {

// The refined meshes, by (material, base mesh).
struct DisplacedMeshes {
    std::map<std::pair<size_t, const Mesh*>, GpuMesh> meshes;
    const GpuMesh* find(size_t material, const Mesh* mesh) const {
        auto it = meshes.find({material, mesh});
        return it == meshes.end() ? nullptr : &it->second;
    }
};

extern const FeatureInfo kDisplacementFeature;

}  // namespace texmap
