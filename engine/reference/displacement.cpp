#include "displacement.h"

#include <cmath>

#include "bump.h"
#include "core/displacement.h"
#include "noise.h"

namespace texmap::reference {

double displacementHeight(const BumpOptions& bump, const Texture* heightMap,
                          const NoiseTables* noise, const glm::dvec2& uv, const glm::dvec3& p) {
    if (bump.source == BumpSource::Height && heightMap && !heightMap->levels.empty())
        return bilinearRepeat(heightMap->levels[0], bump.uvScale * uv).r;
    if (bump.source == BumpSource::Noise && noise)
        return perlinNoise(*noise, bump.scale * p + bump.offset, NoiseWeight::Hermite);
    return 0.0;
}

std::shared_ptr<const Mesh> displacedMesh(const Mesh& mesh,
                                          const std::vector<glm::vec4>& baseTangents,
                                          const SurfaceOptions& options, const Texture* heightMap,
                                          const NoiseTables* noise) {
    const uint32_t level = displacementLevel(options.displacement.level);
    const RefinedTopology topology = refineTopology(mesh, level);
    auto out = std::make_shared<Mesh>();
    out->name = mesh.name + " displaced at level " + std::to_string(level);
    out->shape = MeshShape::Triangles;
    const size_t n = topology.vertices.size();
    out->positions.resize(n);
    out->normals.resize(n);
    out->uvs.resize(n);
    out->tangents.resize(n);
    const bool tangents = baseTangents.size() == mesh.positions.size();
    for (size_t i = 0; i < n; ++i) {
        const RefinedVertex& r = topology.vertices[i];
        glm::dvec3 p(0.0), normal(0.0);
        glm::dvec2 uv(0.0);
        glm::dvec4 t(0.0);
        for (int k = 0; k < 3; ++k) {
            const double b = r.weights[k];
            const uint32_t v = r.base[k];
            p += b * glm::dvec3(mesh.positions[v]);
            normal += b * glm::dvec3(mesh.normals[v]);
            uv += b * glm::dvec2(mesh.uvs[v]);
            if (tangents) t += b * glm::dvec4(baseTangents[v]);
        }
        // n = normalize(sum b_i n_i); no direction below |n|^2 = 1e-12: the vertex stays.
        const double length2 = glm::dot(normal, normal);
        normal = length2 < 1e-12 ? glm::dvec3(0.0) : normal / std::sqrt(length2);
        const double h = displacementHeight(options.bump, heightMap, noise, uv, p);
        out->positions[i] = glm::vec3(p + options.displacement.amount * h * normal);
        out->normals[i] = glm::vec3(normal);
        out->uvs[i] = glm::vec2(uv);
        out->tangents[i] = glm::vec4(glm::vec3(t), t.w < 0.0 ? -1.0f : 1.0f);
    }
    out->indices = topology.indices;
    out->groups.resize(topology.sourceTriangle.size());
    for (size_t t = 0; t < out->groups.size(); ++t)
        out->groups[t] = mesh.groups.empty() ? 0 : mesh.groups[topology.sourceTriangle[t]];
    return out;
}

}  // namespace texmap::reference
