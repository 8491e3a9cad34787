#include "meshes.h"

#include <algorithm>
#include <glm/glm.hpp>
#include <map>
#include <tuple>

#include "../../../shaders/shared/gpu_types.h"
#include "core/tangents.h"
#include "feature_keys.h"

namespace texmap {

namespace {

class MeshesFeature final : public RenderFeature {
  public:
    GpuMeshes gpu;
};

Result<Buffer> vertexBuffer(Context& ctx, const std::vector<gpu::Vertex>& vertices,
                            const std::string& label) {
    TEXMAP_TRY_ASSIGN(
        Buffer buffer,
        createBufferWithData(ctx, vertices.data(), vertices.size() * sizeof(gpu::Vertex),
                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, label));
    ctx.objects().describe(buffer.buffer.serial(),
                           std::to_string(vertices.size()) + " vertices, " +
                               std::to_string(vertices.size() * sizeof(gpu::Vertex)) + " bytes");
    return buffer;
}

}  // namespace

std::vector<gpu::Vertex> meshVertices(const Mesh& mesh) {
    std::vector<gpu::Vertex> vertices(mesh.positions.size());
    const std::vector<glm::vec4> tangents = meshTangents(mesh);  // core/tangents.h
    for (size_t i = 0; i < vertices.size(); ++i)
        vertices[i] = {mesh.positions[i], mesh.normals[i], mesh.uvs[i], tangents[i]};
    return vertices;
}

namespace {

std::vector<gpu::Vertex> expand(const Mesh& mesh, const std::vector<uint32_t>& indices) {
    std::vector<gpu::Vertex> vertices(indices.size());
    const std::vector<glm::vec4> tangents = meshTangents(mesh);  // core/tangents.h
    for (size_t i = 0; i < vertices.size(); ++i) {
        const uint32_t v = indices[i];
        vertices[i] = {mesh.positions[v], mesh.normals[v], mesh.uvs[v], tangents[v]};
    }
    return vertices;
}

// --- Deliberate defects (core/defects.h), host side: each breaks one stiff case of the meshes.

// "degenerate-repaired": a corner at the same position as an earlier corner of its triangle is
// replaced by the next vertex (in buffer order) at a position of its own (a naive repair), so
// that a zero-area triangle covers pixels. By position, not by index: meshes without normals
// arrive as flat soups (core/flat_soup.h), where repeated indices became separate vertices.
std::vector<uint32_t> drawnIndices(const Mesh& mesh, const DefectSet& defects) {
    std::vector<uint32_t> indices = mesh.indices;
    if (!hasDefect(defects, "degenerate-repaired") || mesh.positions.size() < 3) return indices;
    const size_t n = mesh.positions.size();
    const auto& p = mesh.positions;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        uint32_t* c = &indices[t];
        for (int k = 1; k < 3; ++k) {
            auto repeats = [&](uint32_t v) {
                for (int j = 0; j < k; ++j)
                    if (p[v] == p[c[j]]) return true;
                return false;
            };
            for (size_t step = 1; step < n && repeats(c[k]); ++step)
                c[k] = uint32_t((c[k] + 1) % n);
        }
    }
    return indices;
}

// "world-space-float32": positions pass through world space in float32, p' = model^-1 *
// float(model * p), as a renderer without camera-relative drawing (with the model of the first
// object that draws the mesh). At 1e6 from the origin float32 keeps 1/16.
// "soup-smoothed-normals": the normals of vertices at the same position are averaged (welding a
// flat soup back into a smooth mesh).
void applyVertexDefects(std::vector<gpu::Vertex>& vertices, const glm::dmat4& model,
                        const DefectSet& defects) {
    if (hasDefect(defects, "world-space-float32")) {
        const glm::dmat4 inverse = glm::inverse(model);
        for (gpu::Vertex& v : vertices) {
            const glm::vec3 world(model * glm::dvec4(glm::dvec3(v.position), 1.0));
            v.position = glm::vec3(inverse * glm::dvec4(glm::dvec3(world), 1.0));
        }
    }
    if (hasDefect(defects, "soup-smoothed-normals")) {
        std::map<std::tuple<float, float, float>, glm::vec3> sums;
        for (const gpu::Vertex& v : vertices)
            sums[{v.position.x, v.position.y, v.position.z}] += v.normal;
        for (gpu::Vertex& v : vertices) {
            const glm::vec3 sum = sums[{v.position.x, v.position.y, v.position.z}];
            if (glm::length(sum) > 0.0f) v.normal = glm::normalize(sum);
        }
    }
}

Result<GpuMesh> uploadIndexed(Context& ctx, const Mesh& mesh, const glm::dmat4& model,
                              const DefectSet& defects) {
    std::vector<gpu::Vertex> vertices = meshVertices(mesh);
    applyVertexDefects(vertices, model, defects);
    const std::vector<uint32_t> indices = drawnIndices(mesh, defects);
    GpuMesh out;
    TEXMAP_TRY_ASSIGN(out.vertices, vertexBuffer(ctx, vertices, "vertices of " + mesh.name));
    TEXMAP_TRY_ASSIGN(
        out.indices,
        createBufferWithData(ctx, indices.data(), indices.size() * sizeof(uint32_t),
                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "indices of " + mesh.name));
    ctx.objects().describe(out.indices.buffer.serial(),
                           std::to_string(mesh.triangleCount()) + " triangles, " +
                               std::to_string(indices.size() * 4) + " bytes");
    out.indexCount = uint32_t(indices.size());
    out.vertexCount = uint32_t(vertices.size());
    return out;
}

// The same triangles un-indexed. With the defect "soup-drops-last-triangle" the last triangle
// is left out, which the soup-against-indexed test must notice.
Result<GpuMesh> uploadSoup(Context& ctx, const Mesh& mesh, const glm::dmat4& model,
                           const DefectSet& defects) {
    std::vector<gpu::Vertex> vertices = expand(mesh, drawnIndices(mesh, defects));
    applyVertexDefects(vertices, model, defects);
    if (hasDefect(defects, "soup-drops-last-triangle") && vertices.size() >= 3)
        vertices.resize(vertices.size() - 3);
    GpuMesh out;
    TEXMAP_TRY_ASSIGN(out.vertices, vertexBuffer(ctx, vertices, "soup vertices of " + mesh.name));
    out.vertexCount = uint32_t(vertices.size());
    return out;
}

Result<std::unique_ptr<RenderFeature>> createMeshes(FeatureContext& fc) {
    auto feature = std::make_unique<MeshesFeature>();
    for (const SceneObject& o : fc.scene.objects) {
        const Mesh* mesh = o.mesh.get();
        if (feature->gpu.meshes.count(mesh)) continue;
        const DefectSet& defects = fc.options.defects;
        TEXMAP_TRY_ASSIGN(GpuMesh uploaded, fc.options.soup
                                                ? uploadSoup(fc.ctx, *mesh, o.model, defects)
                                                : uploadIndexed(fc.ctx, *mesh, o.model, defects));
        feature->gpu.meshes.emplace(mesh, std::move(uploaded));
    }
    fc.meshes = &feature->gpu;
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string meshesNotNeeded(const Scene& scene, const SceneFeatures&) {
    return scene.objects.empty() ? "the scene has no objects" : "";
}

}  // namespace

std::vector<gpu::Vertex> soupVertices(const Mesh& mesh) {
    return expand(mesh, mesh.indices);
}

// The buffers depend only on which meshes there are (Renderer::reload first gives unchanged
// meshes their previous identity).
std::string meshesKey(const Scene& scene, const SceneNeeds&) {
    return meshIdentityKey(scene);
}

const FeatureInfo kMeshesFeature = {"meshes", "vertex and index buffers", meshesNotNeeded,
                                    createMeshes, meshesKey};

}  // namespace texmap
