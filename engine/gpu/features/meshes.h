// The meshes feature: one vertex buffer (gpu::Vertex, interleaved) and one 32-bit index buffer
// per distinct mesh of the scene, drawn indexed with shared vertices; or, with
// RendererOptions::soup, one vertex buffer of three vertices per triangle (vertex 3t + k is the
// indexed mesh's vertex indices[3t + k]) and no index buffer, drawn with vkCmdDraw.
#pragma once

#include <map>
#include <vector>

#include "../../../shaders/shared/gpu_types.h"
#include "../resources.h"
#include "render_feature.h"

namespace texmap {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;           // empty for a soup
    uint32_t indexCount = 0;  // 0 for a soup
    uint32_t vertexCount = 0;
    bool indexed() const { return indexCount > 0; }
};

struct GpuMeshes {
    std::map<const Mesh*, GpuMesh> meshes;
    const GpuMesh& at(const Mesh* mesh) const { return meshes.at(mesh); }
};

// The indexed mesh's vertices as uploaded: vertex i = the mesh's vertex i, with its tangent
// (core/tangents.h's meshTangents).
std::vector<gpu::Vertex> meshVertices(const Mesh& mesh);

// The soup's vertices of `mesh` in draw order: vertex 3t + k = vertex indices[3t + k].
std::vector<gpu::Vertex> soupVertices(const Mesh& mesh);

extern const FeatureInfo kMeshesFeature;

}  // namespace texmap
