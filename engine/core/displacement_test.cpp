// The refinement both renderers share (core/displacement.h), against hand-written and closed-form
// expectations: the spec's level rule, the pattern's points, counts, orientation and closure, and
// the refined connectivity's sharing of corners and edges.
#include "displacement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace texmap {
namespace {

TEST(Displacement, LevelsAreClampedAndRoundedUpAsTheSpecsEqualSpacing) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(displacementLevel(nan), 1u);
    EXPECT_EQ(displacementLevel(0.0), 1u);
    EXPECT_EQ(displacementLevel(-7.0), 1u);
    EXPECT_EQ(displacementLevel(-inf), 1u);
    EXPECT_EQ(displacementLevel(1.0), 1u);
    EXPECT_EQ(displacementLevel(1.2), 2u);
    EXPECT_EQ(displacementLevel(16.0), 16u);
    EXPECT_EQ(displacementLevel(63.5), 64u);
    EXPECT_EQ(displacementLevel(64.0), 64u);
    EXPECT_EQ(displacementLevel(1e9), 64u);
    EXPECT_EQ(displacementLevel(inf), 64u);
}

double signedArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    // In the (b1, b2) plane of the barycentric domain (corner 0 at the origin).
    return 0.5 * ((b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z));
}

TEST(Displacement, PatternPointsFollowTheSpecsRings) {
    // L = 1: the triangle itself.
    TessellationPattern one = tessellationPattern(1);
    ASSERT_EQ(one.points.size(), 3u);
    ASSERT_EQ(one.triangles.size(), 1u);
    // L = 2: the inner ring degenerates to the centre, joined to the six outer points.
    TessellationPattern two = tessellationPattern(2);
    ASSERT_EQ(two.points.size(), 7u);
    EXPECT_EQ(two.points.back(), glm::dvec3(1.0 / 3.0));
    EXPECT_EQ(two.triangles.size(), 6u);
    // L = 3: the outer edges at thirds; ring 1 is one triangle with the corner near e0 at
    // (1 - 4/9, 2/9, 2/9) (the perpendiculars through the points 1/3 along e0's two edges).
    TessellationPattern three = tessellationPattern(3);
    ASSERT_EQ(three.points.size(), 12u);
    EXPECT_NEAR(three.points[3].x, 2.0 / 3.0, 1e-15);  // edge 0, first point from corner 0
    EXPECT_NEAR(three.points[3].y, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(three.points[9].x, 5.0 / 9.0, 1e-15);
    EXPECT_NEAR(three.points[9].y, 2.0 / 9.0, 1e-15);
    EXPECT_NEAR(three.points[9].z, 2.0 / 9.0, 1e-15);
    EXPECT_EQ(three.triangles.size(), 13u);
}

TEST(Displacement, PatternsTileTheTriangleCounterClockwiseWithTheClosedFormCounts) {
    for (uint32_t level = 1; level <= 64; ++level) {
        SCOPED_TRACE("level " + std::to_string(level));
        const TessellationPattern p = tessellationPattern(level);
        EXPECT_EQ(p.points.size(), patternPointCount(level));
        EXPECT_EQ(p.triangles.size(), patternTriangleCount(level));
        for (const glm::dvec3& b : p.points) {
            EXPECT_NEAR(b.x + b.y + b.z, 1.0, 1e-12);
            EXPECT_GE(std::min({b.x, b.y, b.z}), -1e-15);
        }
        // Every triangle counter-clockwise (positive area) and the areas sum to the domain's
        // (1/2 in the (b1, b2) plane); every inner edge is shared by exactly two triangles and the
        // 3L boundary edges by one: no gap, no overlap.
        double area = 0.0;
        std::map<std::pair<uint32_t, uint32_t>, int> edges;
        for (const glm::uvec3& t : p.triangles) {
            const double a = signedArea(p.points[t.x], p.points[t.y], p.points[t.z]);
            EXPECT_GT(a, 0.0);
            area += a;
            for (int k = 0; k < 3; ++k) {
                const uint32_t u = t[k], v = t[(k + 1) % 3];
                ++edges[{std::min(u, v), std::max(u, v)}];
            }
        }
        EXPECT_NEAR(area, 0.5, 1e-12);
        size_t boundary = 0;
        for (const auto& [edge, count] : edges) {
            EXPECT_LE(count, 2);
            boundary += count == 1 ? 1 : 0;
        }
        EXPECT_EQ(boundary, 3u * level);
    }
}

// Two triangles sharing the edge (1, 2), listed in opposite directions.
Mesh twoTriangles() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    m.indices = {0, 1, 2, 2, 1, 3};
    m.groups = {0, 0};
    return m;
}

TEST(Displacement, SharedEdgesAndCornersAreOneVertexEach) {
    const Mesh mesh = twoTriangles();
    for (uint32_t level : {1u, 2u, 5u, 8u}) {
        SCOPED_TRACE("level " + std::to_string(level));
        const RefinedTopology r = refineTopology(mesh, level);
        const uint64_t interior = patternPointCount(level) - 3 * level;
        // 4 corners, 5 distinct edges of L - 1 points, and each triangle's interior points.
        EXPECT_EQ(r.vertices.size(), 4 + 5 * (level - 1) + 2 * interior);
        EXPECT_EQ(r.indices.size(), 6 * patternTriangleCount(level));
        const RefinedSize closed = refinedSize(mesh, level);
        EXPECT_EQ(closed.vertices, r.vertices.size());
        EXPECT_EQ(closed.triangles * 3, r.indices.size());
        // No two records describe the same point: a shared point has one vertex.
        std::set<std::tuple<uint32_t, uint32_t, uint32_t, double, double, double>> seen;
        for (const RefinedVertex& v : r.vertices) {
            EXPECT_TRUE(
                seen.insert({v.base.x, v.base.y, v.base.z, v.weights.x, v.weights.y, v.weights.z})
                    .second);
            // An edge's point is described from its lower-index end.
            if (v.weights.z == 0.0 && v.weights.y > 0.0) EXPECT_LT(v.base.x, v.base.y);
        }
        // The refined triangles over the shared edge: edge (1, 2) appears in exactly two
        // refined triangles per segment, one from each side.
        std::map<std::pair<uint32_t, uint32_t>, int> edges;
        for (size_t t = 0; t < r.indices.size() / 3; ++t)
            for (int k = 0; k < 3; ++k) {
                const uint32_t u = r.indices[3 * t + k], v = r.indices[3 * t + (k + 1) % 3];
                ++edges[{std::min(u, v), std::max(u, v)}];
            }
        size_t boundary = 0;
        for (const auto& [edge, count] : edges) {
            EXPECT_LE(count, 2);
            boundary += count == 1 ? 1 : 0;
        }
        EXPECT_EQ(boundary, 4u * level);  // the square's outline only
    }
}

TEST(Displacement, SourceTrianglesKeepTheBaseOrder) {
    const RefinedTopology r = refineTopology(twoTriangles(), 3);
    ASSERT_EQ(r.sourceTriangle.size(), 26u);
    for (size_t t = 0; t < 13; ++t) EXPECT_EQ(r.sourceTriangle[t], 0u);
    for (size_t t = 13; t < 26; ++t) EXPECT_EQ(r.sourceTriangle[t], 1u);
}

TEST(Displacement, SphereCountsMatchTheClosedForm) {
    const Mesh sphere = makeUvSphere(8, 16);
    for (uint32_t level : {1u, 4u, 16u}) {
        const RefinedTopology r = refineTopology(sphere, level);
        const RefinedSize s = refinedSize(sphere, level);
        EXPECT_EQ(s.vertices, r.vertices.size());
        EXPECT_EQ(s.triangles, r.indices.size() / 3);
        EXPECT_EQ(s.vertexBytes, 48 * s.vertices);
    }
}

}  // namespace
}  // namespace texmap
