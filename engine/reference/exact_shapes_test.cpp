// The reference's exact shapes (exact_shapes.h) and the compute path's rules (computePathOptions):
// intersections against closed forms, the UV against the tessellation's own vertices (both come
// from mesh.h's definition), the chain-rule gradient against central differences in double, the
// tangent triangle's barycentric reproduction, and whole renders: an exact sphere's silhouette and
// normal where a coarse tessellation's differ, and no footprint interval under ray differentials.
#include "exact_shapes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/scene.h"
#include "core/tangents.h"
#include "reference.h"

namespace texmap::reference {
namespace {

TEST(ExactShapes, SphereRootsInClosedForm) {
    // From (0, 0, 5) towards -z: the sphere at t = 4 (and 6 behind it).
    auto t = intersectShape(MeshShape::Sphere, {0, 0, 5}, {0, 0, -2}, 0.0, 1e9);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 2.0, 1e-15);  // d has length 2
    // Inside the sphere: the far root.
    t = intersectShape(MeshShape::Sphere, {0, 0, 0.5}, {0, 0, -1}, 0.0, 1e9);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 1.5, 1e-15);
    // Offset by b from the axis: t = 5 - sqrt(1 - b^2); a ray passing by at 1.001 misses.
    t = intersectShape(MeshShape::Sphere, {0.6, 0, 5}, {0, 0, -1}, 0.0, 1e9);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 5.0 - 0.8, 1e-14);
    EXPECT_FALSE(intersectShape(MeshShape::Sphere, {1.001, 0, 5}, {0, 0, -1}, 0.0, 1e9));
    // A far camera keeps the precision (1e6 away, 1e-3 off the axis).
    t = intersectShape(MeshShape::Sphere, {1e-3, 0, 1e6}, {0, 0, -1}, 0.0, 1e9);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 1e6 - std::sqrt(1.0 - 1e-6), 1e-9);
    // The near and far limits.
    EXPECT_FALSE(intersectShape(MeshShape::Sphere, {0, 0, 5}, {0, 0, -1}, 0.0, 3.9));
    EXPECT_FALSE(intersectShape(MeshShape::Sphere, {0, 0, 5}, {0, 0, -1}, 6.1, 1e9));
}

TEST(ExactShapes, PlaneIsTheUnitSquare) {
    auto t = intersectShape(MeshShape::Plane, {0.5, 2, -0.25}, {0, -1, 0}, 0.0, 1e9);
    ASSERT_TRUE(t);
    EXPECT_EQ(*t, 2.0);
    EXPECT_FALSE(intersectShape(MeshShape::Plane, {1.01, 2, 0}, {0, -1, 0}, 0.0, 1e9));
    EXPECT_FALSE(intersectShape(MeshShape::Plane, {0, 2, 0}, {1, 0, 0}, 0.0, 1e9));  // parallel
    const ShapeSurface s = shapeSurface(MeshShape::Plane, {0.5, 1e-9, -0.25});
    EXPECT_EQ(s.point, glm::dvec3(0.5, 0.0, -0.25));
    EXPECT_EQ(s.uv, glm::dvec2(0.75, 0.625));
}

// The tessellated sphere's vertices are points of the exact sphere with the exact UV (mesh.h
// states both with the same formulas), away from the seam column (u = 1 there, 0 here) and the
// poles (any u there).
TEST(ExactShapes, SphereUvMatchesTheTessellationsVertices) {
    const Mesh m = makeUvSphere(12, 24);
    EXPECT_EQ(m.shape, MeshShape::Sphere);
    EXPECT_EQ(makePlane(3).shape, MeshShape::Plane);
    EXPECT_EQ(makeCube().shape, MeshShape::Triangles);
    int checked = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::dvec2 uv(m.uvs[i]);
        if (uv.x >= 1.0 || uv.y <= 0.0 || uv.y >= 1.0) continue;
        const ShapeSurface s = shapeSurface(MeshShape::Sphere, glm::dvec3(m.positions[i]));
        EXPECT_NEAR(s.uv.x, uv.x, 1e-6) << i;
        EXPECT_NEAR(s.uv.y, uv.y, 1e-6) << i;
        EXPECT_NEAR(glm::length(s.normal - glm::dvec3(m.normals[i])), 0.0, 1e-6);
        ++checked;
    }
    EXPECT_EQ(checked, 11 * 24);
}

TEST(ExactShapes, SphereUvGradientIsTheChainRule) {
    for (const glm::dvec3 p :
         {glm::dvec3(0.3, 0.4, -0.5), glm::dvec3(-0.7, -0.1, 0.2), glm::dvec3(0.1, 0.98, 0.05)}) {
        const ShapeSurface s = shapeSurface(MeshShape::Sphere, p);
        const double h = 1e-6;
        for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 e(0.0);
            e[axis] = h;
            // The UV of a point off the sphere is that of its direction (uv depends on p/|p|),
            // so central differences in R^3 give the gradient restricted to the tangent plane
            // plus the radial part, which is zero.
            const ShapeSurface a = shapeSurface(MeshShape::Sphere, s.point + e),
                               b = shapeSurface(MeshShape::Sphere, s.point - e);
            const glm::dvec2 numeric = (a.uv - b.uv) / (2.0 * h);
            const glm::dvec3 t = e / h - glm::dot(e / h, s.normal) * s.normal;  // tangent part
            EXPECT_NEAR(numeric.x, glm::dot(s.du, t), 1e-6) << axis;
            EXPECT_NEAR(numeric.y, glm::dot(s.dv, t), 1e-6) << axis;
        }
    }
    // At the pole the guard keeps the gradient finite and large.
    const ShapeSurface pole = shapeSurface(MeshShape::Sphere, {0, 1, 0});
    EXPECT_TRUE(std::isfinite(pole.dv.y));
    EXPECT_GT(std::abs(pole.dv.y), 1e5);
    EXPECT_EQ(pole.uv, glm::dvec2(0.0, 0.0));
    EXPECT_NEAR(shapeSurface(MeshShape::Sphere, {0, 0, -1}).uv.x, 0.25, 1e-15);  // phi = pi/2
}

TEST(ExactShapes, TangentTriangleReproducesPointNormalAndUvChange) {
    const ShapeSurface s = shapeSurface(MeshShape::Sphere, glm::normalize(glm::dvec3(1, 2, -3)));
    Mesh tri;
    tangentTriangle(s, tri);
    ASSERT_EQ(tri.indices.size(), 3u);
    const glm::dvec3 p0(tri.positions[0]), p1(tri.positions[1]), p2(tri.positions[2]);
    EXPECT_NEAR(glm::length(p0 - s.point), 0.0, 1e-7);
    const glm::dvec3 plane = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    EXPECT_NEAR(glm::dot(plane, s.normal), 1.0, 1e-6);
    // An offset in the plane: its barycentric change of UV is J offset.
    const glm::dvec3 offset = 0.3 * (p1 - p0) - 0.2 * (p2 - p0);
    const glm::dvec2 viaTriangle = 0.3 * (glm::dvec2(tri.uvs[1]) - glm::dvec2(tri.uvs[0])) -
                                   0.2 * (glm::dvec2(tri.uvs[2]) - glm::dvec2(tri.uvs[0]));
    EXPECT_NEAR(viaTriangle.x, glm::dot(s.du, offset), 1e-6);
    EXPECT_NEAR(viaTriangle.y, glm::dot(s.dv, offset), 1e-6);
}

Scene sphereScene(int rings, int segments) {
    const std::string json = R"({"camera": {"position": [0, 0, 4], "fov": 30},
        "objects": [{"mesh": {"type": "sphere", "rings": )" +
                             std::to_string(rings) + R"(, "segments": )" +
                             std::to_string(segments) + R"(},
                     "material": {"kind": "tiles", "size": 10, "colors": [[0.5, 0.5, 0.5], [0.5, 0.5, 0.5]]}}],
        "lights": [{"type": "directional", "direction": [0, 0, -1]}]})";
    auto scene = parseScene(json, "sphere.json");
    EXPECT_TRUE(scene) << (scene ? "" : scene.error().message);
    return scene ? *scene : Scene{};
}

// An exact sphere is the sphere: the ray grazing at angle asin(1/4) from the camera at distance 4
// is its silhouette, and the normal at any hit is the point; an 8 x 16 tessellation is neither.
TEST(ExactShapes, TracerSeesTheExactSphere) {
    const Scene scene = sphereScene(8, 16);
    auto exact = Tracer::create(scene, nullptr, 1, true);
    auto coarse = Tracer::create(scene, nullptr, 1, false);
    ASSERT_TRUE(exact && coarse);
    const double edge = std::tan(std::asin(0.25));  // the silhouette's tangent of angle
    const glm::dvec3 inside(edge * 0.999, 0, -1), outside(edge * 1.001, 0, -1);
    EXPECT_TRUE(exact->traceDirection(inside).hit);
    EXPECT_FALSE(exact->traceDirection(outside).hit);
    EXPECT_FALSE(coarse->traceDirection(inside).hit) << "the facets lie inside the sphere";
    const Sample s = exact->traceDirection(glm::dvec3(0.1, 0.13, -1));
    ASSERT_TRUE(s.hit);
    EXPECT_NEAR(glm::length(s.worldPoint), 1.0, 1e-7);
    EXPECT_NEAR(glm::length(s.normal - s.worldPoint), 0.0, 1e-6);
    const Sample c = coarse->traceDirection(glm::dvec3(0.1, 0.13, -1));
    EXPECT_GT(std::abs(glm::length(c.worldPoint) - 1.0), 1e-3);
}

// Gouraud lights vertices: a Gouraud sphere is traced as its triangles even with exact shapes
// (the ray that hits the exact sphere between the facets misses), while a bumped Phong sphere stays
// exact and gets the parametrisation's frame: dp/du along (z, 0, -x), and dp/dv downwards.
TEST(ExactShapes, GouraudSpheresAreTracedAsTheirTriangles) {
    Scene scene = sphereScene(8, 16);
    scene.materials[0].surface.shading = ShadingRate::PerVertex;
    auto gouraud = Tracer::create(scene, nullptr, 1, true);
    ASSERT_TRUE(gouraud) << gouraud.error().message;
    const double edge = std::tan(std::asin(0.25));
    EXPECT_FALSE(gouraud->traceDirection(glm::dvec3(edge * 0.999, 0, -1)).hit)
        << "the facets lie inside the sphere";
    scene.materials[0].surface.shading = ShadingRate::PerFragment;
    EXPECT_TRUE(Tracer::create(scene, nullptr, 1, true)
                    ->traceDirection(glm::dvec3(edge * 0.999, 0, -1))
                    .hit);
}

TEST(ExactShapes, TangentTriangleFramesFollowTheParametrisation) {
    // The sphere at p = (sin t cos f, cos t, -sin t sin f): dp/du is 2 pi (p.z, 0, -p.x), dp/dv
    // is pi (cos t cos f, -sin t, -cos t sin f), so bitangent = -(n x t): handedness -1.
    const glm::dvec3 p = glm::normalize(glm::dvec3(0.3, 0.4, 0.5));
    Mesh tri;
    tangentTriangle(shapeSurface(MeshShape::Sphere, p), tri);
    const std::vector<glm::vec4> frames = computeTangents(tri);
    ASSERT_EQ(frames.size(), 3u);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(p.z, 0.0, -p.x));
    EXPECT_NEAR(glm::length(glm::dvec3(frames[0]) - expected), 0.0, 1e-5);
    EXPECT_EQ(frames[0].w, -1.0f);
    // The plane: dp/du = +x; v = (1 - z) / 2 grows towards -z = +(n x t) with n = +y.
    tangentTriangle(shapeSurface(MeshShape::Plane, glm::dvec3(0.2, 0.0, -0.4)), tri);
    const std::vector<glm::vec4> plane = computeTangents(tri);
    EXPECT_NEAR(glm::length(glm::dvec3(plane[0]) - glm::dvec3(1, 0, 0)), 0.0, 1e-6);
    EXPECT_EQ(plane[0].w, 1.0f);
}

// Under ray differentials the footprint rule widens nothing; under finite differences it does,
// on a noise plane seen at a grazing angle.
TEST(ExactShapes, RayDifferentialsLeaveNoFootprintInterval) {
    auto scene = parseScene(R"({"camera": {"position": [0, 0.4, 3], "target": [0, 0, -5]},
        "objects": [{"mesh": "plane", "transform": {"scale": 20},
                     "material": {"kind": "noise", "field": "fbm", "octaves": 6, "scale": 4}}],
        "lights": [{"type": "directional", "direction": [0, -1, 0]}]})",
                            "noise-plane.json");
    ASSERT_TRUE(scene) << scene.error().message;
    Options raster;
    raster.width = 48;
    raster.height = 32;
    const Options compute = computePathOptions(raster);
    EXPECT_TRUE(compute.exactShapes);
    auto a = render(*scene, raster), b = render(*scene, compute);
    ASSERT_TRUE(a && b);
    size_t footprintA = 0, footprintB = 0;
    for (size_t i = 0; i < a->boundRules.size(); ++i) {
        footprintA += (a->boundRules[i] & kRuleFootprint) ? 1 : 0;
        footprintB += (b->boundRules[i] & kRuleFootprint) ? 1 : 0;
    }
    EXPECT_GT(footprintA, 50u);
    EXPECT_EQ(footprintB, 0u);
}

}  // namespace
}  // namespace texmap::reference
