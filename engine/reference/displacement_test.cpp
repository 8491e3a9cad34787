// The reference's displacement (displacement.h) against analytic expectations: a constant
// height lifts a plane by exactly a h, a noise height moves each vertex by a n(scale p + offset)
// evaluated independently, the interpolated attributes are the base's, and a displaced sphere
// stays closed where its seam's duplicated vertices meet.
#include "displacement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "core/displacement.h"
#include "noise.h"

namespace texmap::reference {
namespace {

Texture constantTexture(double value) {
    Texture t;
    TextureLevel level;
    level.width = level.height = 4;
    level.texels.assign(16, glm::dvec4(value, 0.0, 0.0, 1.0));
    t.levels.push_back(level);
    return t;
}

SurfaceOptions heightOptions(double amount, double level) {
    SurfaceOptions o;
    o.bump.source = BumpSource::Height;
    o.displacement.enabled = true;
    o.displacement.amount = amount;
    o.displacement.level = level;
    return o;
}

TEST(ReferenceDisplacement, ConstantHeightLiftsAPlaneByAmountTimesHeight) {
    const Mesh plane = makePlane(2);
    const Texture half = constantTexture(0.5);
    const auto mesh =
        displacedMesh(plane, std::vector<glm::vec4>(plane.positions.size(), glm::vec4(1, 0, 0, 1)),
                      heightOptions(0.3, 5), &half, nullptr);
    EXPECT_EQ(mesh->positions.size(), refinedSize(plane, 5).vertices);
    for (size_t i = 0; i < mesh->positions.size(); ++i) {
        EXPECT_NEAR(mesh->positions[i].y, 0.15, 1e-7);
        EXPECT_NEAR(mesh->normals[i].y, 1.0, 1e-7);
        // uv = ((x + 1) / 2, (1 - z) / 2) on the plane, interpolated linearly: still so.
        EXPECT_NEAR(mesh->uvs[i].x, (mesh->positions[i].x + 1.0) / 2.0, 1e-6);
        EXPECT_NEAR(mesh->uvs[i].y, (1.0 - mesh->positions[i].z) / 2.0, 1e-6);
        EXPECT_EQ(mesh->tangents[i], glm::vec4(1, 0, 0, 1));
    }
    EXPECT_EQ(mesh->indices.size(), 3 * refinedSize(plane, 5).triangles);
}

TEST(ReferenceDisplacement, NoiseHeightMovesEachVertexByTheNoiseAtItsBasePoint) {
    const Mesh plane = makePlane(1);
    const NoiseTables tables = makeNoiseTables(0);
    SurfaceOptions o;
    o.bump.source = BumpSource::Noise;
    o.bump.scale = 3.0;
    o.bump.offset = glm::dvec3(0.25, 0.5, 0.125);
    o.displacement.enabled = true;
    o.displacement.amount = 0.2;
    o.displacement.level = 7;
    const auto mesh = displacedMesh(plane, {}, o, nullptr, &tables);
    for (size_t i = 0; i < mesh->positions.size(); ++i) {
        const glm::dvec3 base(mesh->positions[i].x, 0.0, mesh->positions[i].z);
        const double n = perlinNoise(tables, 3.0 * base + o.bump.offset, NoiseWeight::Hermite);
        EXPECT_NEAR(mesh->positions[i].y, 0.2 * n, 1e-6);
    }
}

TEST(ReferenceDisplacement, ZeroAmountKeepsThePointsOnTheBaseTriangles) {
    const Mesh sphere = makeUvSphere(4, 8);
    const Texture one = constantTexture(1.0);
    const auto mesh = displacedMesh(sphere, {}, heightOptions(0.0, 3), &one, nullptr);
    // Each refined vertex lies in the plane of its base triangle (a chord, inside the sphere).
    for (size_t i = 0; i < mesh->positions.size(); ++i)
        EXPECT_LE(glm::length(glm::dvec3(mesh->positions[i])), 1.0 + 1e-6);
}

// The sphere's seam column is duplicated (u = 0 and u = 1, the same positions and normals): with
// a constant height both copies move alike, so every edge used by one refined triangle only is
// matched by another at the same place (closed by position), and the pole fans' shared vertices
// stay one point.
TEST(ReferenceDisplacement, DisplacedSphereIsClosedByPosition) {
    const Mesh sphere = makeUvSphere(6, 12);
    const Texture one = constantTexture(1.0);
    const auto mesh = displacedMesh(sphere, {}, heightOptions(0.2, 4), &one, nullptr);
    using Key = std::tuple<long, long, long, long, long, long>;
    auto quantise = [](const glm::vec3& p) { return glm::ivec3(glm::round(glm::dvec3(p) * 1e5)); };
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < mesh->triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const uint32_t u = mesh->indices[3 * t + k], v = mesh->indices[3 * t + (k + 1) % 3];
            ++edges[{std::min(u, v), std::max(u, v)}];
        }
    std::map<Key, int> open;
    for (const auto& [edge, count] : edges) {
        if (count != 1) continue;
        glm::ivec3 a = quantise(mesh->positions[edge.first]),
                   b = quantise(mesh->positions[edge.second]);
        if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
        if (a == b) continue;  // a pole fan's degenerate edge
        ++open[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
    EXPECT_FALSE(open.empty());  // the seam is there
    for (const auto& [key, count] : open) EXPECT_EQ(count, 2) << "an open edge: a crack";
}

}  // namespace
}  // namespace texmap::reference
