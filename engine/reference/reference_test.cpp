// Unit tests of the CPU reference against analytic expectations. Colours are checked in double
// through Tracer (tolerance 1e-9 unless stated), and frames (float storage) to float precision.
#include "reference.h"

#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <set>

#include "core/scene.h"
#include "materials.h"

namespace texmap::reference {
namespace {

Scene parse(const std::string& json) {
    Result<Scene> scene = parseScene(json, "test.json");
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
    return scene.ok() ? std::move(scene).value() : Scene{};
}

Frame renderOk(const Scene& scene, Options options) {
    Result<Frame> frame = render(scene, options);
    EXPECT_TRUE(frame.ok()) << (frame.ok() ? "" : frame.error().message);
    return frame.ok() ? std::move(frame).value() : Frame{};
}

Tracer tracerOk(const Scene& scene, const Frame* environment = nullptr) {
    Result<Tracer> tracer = Tracer::create(scene, environment);
    if (!tracer.ok()) ADD_FAILURE() << tracer.error().message;
    return std::move(tracer).value();
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                const std::string& what = "") {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

// A camera straight above the origin looking down (-y), image "up" = -z, so image x runs along
// +x and image rows go from -z (top) to +z (bottom).
const char* kTopCamera = R"("camera": {"position": [0, 5, 0], "target": [0, 0, 0],
                                        "up": [0, 0, -1], "fov": 60})";

// --- materials -----------------------------------------------------------------------------

MaterialDesc stripes(const std::string& blend, double width = 0.5) {
    MaterialDesc m;
    m.kind = "stripes";
    m.name = "s";
    m.vectors = {{"axis", {1, 0, 0}}, {"color0", {0.1, 0.2, 0.3}}, {"color1", {0.9, 0.7, 0.5}}};
    m.scalars = {{"width", width}};
    m.options = {{"blend", blend}};
    return m;
}

MaterialDesc tiles(double size = 1.0) {
    MaterialDesc m;
    m.kind = "tiles";
    m.name = "t";
    m.vectors = {{"color0", {0.2, 0.4, 0.6}}, {"color1", {0.8, 0.1, 0.3}}};
    m.scalars = {{"size", size}};
    return m;
}

TEST(ReferenceMaterials, HardStripesFollowTheSignOfTheSine) {
    const MaterialDesc m = stripes("hard", 0.5);
    // sin(pi s / w) > 0 for s/w in (0, 1): color1; for s/w in (1, 2) or (-1, 0): color0.
    EXPECT_EQ(materialAlbedo(m, {0.25, 7, -3}), m.vector("color1"));
    EXPECT_EQ(materialAlbedo(m, {0.75, 0, 0}), m.vector("color0"));
    EXPECT_EQ(materialAlbedo(m, {-0.25, 0, 0}), m.vector("color0"));
    EXPECT_EQ(materialAlbedo(m, {1.25, 0, 0}), m.vector("color1"));
    // Region = floor(s / w): different on either side of each edge, equal within a stripe.
    EXPECT_EQ(materialRegion(m, {0.1, 0, 0}), materialRegion(m, {0.4, 5, 5}));
    EXPECT_NE(materialRegion(m, {0.49, 0, 0}), materialRegion(m, {0.51, 0, 0}));
    EXPECT_NE(materialRegion(m, {-0.01, 0, 0}), materialRegion(m, {0.01, 0, 0}));
    EXPECT_EQ(materialRegion(m, {0.1, 0, 0}), foldToUint32(0));
    EXPECT_EQ(materialRegion(m, {-0.1, 0, 0}), foldToUint32(-1));
}

TEST(ReferenceMaterials, SmoothStripesBlendWithTheSine) {
    const MaterialDesc m = stripes("smooth", 0.5);
    const glm::dvec3 c0 = m.vector("color0"), c1 = m.vector("color1");
    expectNear(materialAlbedo(m, {0.25, 0, 0}), c1, 1e-15);   // t = 1
    expectNear(materialAlbedo(m, {-0.25, 0, 0}), c0, 1e-15);  // t = 0
    expectNear(materialAlbedo(m, {0.0, 0, 0}), 0.5 * (c0 + c1), 1e-15);
    const double s = 0.1, t = 0.5 * (1.0 + std::sin(std::numbers::pi * s / 0.5));
    expectNear(materialAlbedo(m, {s, 3, 4}), (1 - t) * c0 + t * c1, 1e-15);
    EXPECT_EQ(materialRegion(m, {0.49, 0, 0}), 0u);
    EXPECT_EQ(materialRegion(m, {0.51, 0, 0}), 0u);
}

TEST(ReferenceMaterials, StripesUseTheAxis) {
    MaterialDesc m = stripes("hard", 1.0);
    m.vectors["axis"] = glm::normalize(glm::dvec3(1, 1, 0));
    // s = (x + y) / sqrt(2): (0.3, 0.3, 0) -> s = 0.42 in (0, 1); (-0.3, -0.3, 9) -> s < 0.
    EXPECT_EQ(materialAlbedo(m, {0.3, 0.3, 0}), m.vector("color1"));
    EXPECT_EQ(materialAlbedo(m, {-0.3, -0.3, 9}), m.vector("color0"));
}

TEST(ReferenceMaterials, TilesParityAndRegions) {
    const MaterialDesc m = tiles(0.5);
    EXPECT_EQ(materialAlbedo(m, {0.1, 0.1, 0.1}), m.vector("color0"));     // 0 + 0 + 0
    EXPECT_EQ(materialAlbedo(m, {0.6, 0.1, 0.1}), m.vector("color1"));     // 1 + 0 + 0
    EXPECT_EQ(materialAlbedo(m, {-0.1, 0.1, 0.1}), m.vector("color1"));    // -1 + 0 + 0
    EXPECT_EQ(materialAlbedo(m, {-0.1, -0.1, 0.1}), m.vector("color0"));   // -2
    EXPECT_EQ(materialAlbedo(m, {-0.6, -0.1, -0.1}), m.vector("color0"));  // -2 - 1 - 1 = -4
    EXPECT_EQ(materialAlbedo(m, {-0.6, -0.1, 0.1}), m.vector("color1"));   // -3
}

TEST(ReferenceMaterials, TilesNegativeCellsAndRegions) {
    const MaterialDesc m = tiles(0.5);
    std::set<uint32_t> ids;
    for (int x = -2; x < 2; ++x)
        for (int y = -2; y < 2; ++y)
            for (int z = -2; z < 2; ++z) {
                const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) * 0.5;
                const bool even = (x + y + z) % 2 == 0;
                EXPECT_EQ(materialAlbedo(m, p), m.vector(even ? "color0" : "color1"));
                ids.insert(materialRegion(m, p));
                EXPECT_EQ(materialRegion(m, p), materialRegion(m, p + 0.2));  // same cell
            }
    EXPECT_EQ(ids.size(), 64u);  // every cell its own region
}

TEST(ReferenceMaterials, UnknownKindIsRejected) {
    MaterialDesc m;
    m.kind = "nope";
    EXPECT_FALSE(checkMaterial(m).ok());
    EXPECT_EQ(findMaterialEvaluator("nope"), nullptr);
    EXPECT_TRUE(std::isnan(materialAlbedo(m, {0, 0, 0}).x));
    MaterialDesc missing = tiles();
    missing.scalars.clear();
    EXPECT_FALSE(checkMaterial(missing).ok());
    MaterialDesc badOption = stripes("wavy");
    EXPECT_FALSE(checkMaterial(badOption).ok());
    EXPECT_TRUE(checkMaterial(stripes("hard")).ok());
    EXPECT_TRUE(checkMaterial(tiles()).ok());
}

// --- ray/triangle --------------------------------------------------------------------------

TEST(ReferenceBvh, SharedEdgeAndVertexAreHit) {
    // Two triangles sharing the diagonal (-1,-1,0)-(1,1,0); rays exactly through the diagonal
    // and through a shared vertex must hit one of them.
    std::vector<BvhTriangle> tris = {
        {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, 0, 0},
        {{-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, 0, 1},
    };
    const Bvh bvh(tris);
    for (double s : {-0.75, -0.3, 0.0, 0.123456789, 0.5}) {
        auto hit = bvh.intersect({s, s, 3}, {0, 0, -1}, 0.0, 10.0);
        ASSERT_TRUE(hit) << s;
        EXPECT_NEAR(hit->t, 3.0, 1e-15);
        EXPECT_EQ(hit->triangle, 0u);  // tie broken by the smaller index
    }
    EXPECT_TRUE(bvh.intersect({-1, -1, 3}, {0, 0, -1}, 0.0, 10.0));
    EXPECT_FALSE(bvh.intersect({1.01, 0, 3}, {0, 0, -1}, 0.0, 10.0));
    // Two-sided: from behind.
    EXPECT_TRUE(bvh.intersect({0.2, 0.1, -3}, {0, 0, 1}, 0.0, 10.0));
}

TEST(ReferenceBvh, BarycentricsAndDegenerateTriangles) {
    auto hit = intersectTriangle({0.2, 0.3, 5}, {0, 0, -2}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.5, 1e-15);  // in units of the (non-unit) direction
    expectNear(hit->barycentric, {0.5, 0.2, 0.3}, 1e-15);
    EXPECT_TRUE(isDegenerate({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
    EXPECT_TRUE(isDegenerate({0, 0, 0}, {0, 0, 0}, {0, 1, 0}));
    EXPECT_FALSE(isDegenerate({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
    const Bvh bvh({{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, 0, 0}});
    EXPECT_EQ(bvh.triangleCount(), 0u);
}

TEST(ReferenceBvh, AgreesWithBruteForce) {
    // A transformed sphere plus a plane; random rays, some from inside the sphere.
    std::vector<BvhTriangle> tris;
    const Mesh sphere = makeUvSphere(12, 24), plane = makePlane(3);
    const glm::dmat4 models[2] = {
        glm::dmat4(glm::dvec4(1.5, 0.2, 0, 0), glm::dvec4(0, 0.8, 0.1, 0),
                   glm::dvec4(0.3, 0, 1.1, 0), glm::dvec4(0.1, -0.2, 0.3, 1)),
        glm::dmat4(glm::dvec4(2, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 2, 0),
                   glm::dvec4(0, -1, 0, 1))};
    const Mesh* meshes[2] = {&sphere, &plane};
    for (uint32_t o = 0; o < 2; ++o)
        for (uint32_t t = 0; t < meshes[o]->triangleCount(); ++t) {
            glm::dvec3 v[3];
            for (int c = 0; c < 3; ++c)
                v[c] = glm::dvec3(
                    models[o] *
                    glm::dvec4(glm::dvec3(meshes[o]->positions[meshes[o]->indices[3 * t + c]]),
                               1.0));
            tris.push_back({v[0], v[1], v[2], o, t});
        }
    const Bvh bvh(tris);
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> uniform(-3.0, 3.0);
    int hits = 0;
    for (int r = 0; r < 2000; ++r) {
        const glm::dvec3 origin = glm::dvec3(uniform(random), uniform(random), uniform(random)) *
                                  (r % 4 == 0 ? 0.2 : 1.0);
        const glm::dvec3 direction(uniform(random), uniform(random), uniform(random));
        const double tMin = r % 3 == 0 ? 0.3 : 0.0, tMax = r % 5 == 0 ? 1.0 : 100.0;
        std::optional<RayHit> expected;
        for (const BvhTriangle& tri : tris) {
            if (isDegenerate(tri.v0, tri.v1, tri.v2)) continue;
            auto hit = intersectTriangle(origin, direction, tri.v0, tri.v1, tri.v2, tMin, tMax);
            if (hit &&
                (!expected || hit->t < expected->t)) {  // tris are in (object, triangle) order
                expected = hit;
                expected->object = tri.object;
                expected->triangle = tri.triangle;
            }
        }
        const std::optional<RayHit> actual = bvh.intersect(origin, direction, tMin, tMax);
        ASSERT_EQ(actual.has_value(), expected.has_value()) << r;
        if (!actual) continue;
        ++hits;
        EXPECT_EQ(actual->t, expected->t) << r;
        EXPECT_EQ(actual->object, expected->object) << r;
        EXPECT_EQ(actual->triangle, expected->triangle) << r;
    }
    EXPECT_GT(hits, 500);
}

// --- camera and geometry -------------------------------------------------------------------

TEST(Reference, CentreRayHitsTheExpectedObjectPointOfATiledPlane) {
    // Plane y = 0 scaled by 4 (object point = world point / 4), tiles of object size 0.5.
    const Scene scene = parse(std::string("{") + kTopCamera + R"(,
        "objects": [{"mesh": "plane", "transform": {"scale": 4},
                     "material": {"kind": "tiles", "size": 0.5,
                                  "colors": [[0.2, 0.4, 0.6], [0.8, 0.1, 0.3]]}}],
        "ambient": [1, 1, 1]})");
    const Tracer tracer = tracerOk(scene);
    const int w = 101, h = 101;  // odd, so the centre pixel's centre is ndc (0, 0) exactly
    const Sample centre = tracer.trace(50.5, 50.5, w, h);
    ASSERT_TRUE(centre.hit);
    EXPECT_NEAR(centre.depth, 5.0, 1e-12);
    expectNear(centre.objectPoint, {0, 0, 0}, 1e-12);
    expectNear(centre.normal, {0, 1, 0}, 1e-15);

    // Every pixel: the ray o + t d meets y = 0 at t = 5 / -d.y, object point = world / 4.
    const MaterialDesc& m = scene.materials[0];
    Frame frame = renderOk(scene, {.width = w, .height = h, .threads = 2});
    int checked = 0;
    for (int y = 0; y < h; y += 5) {
        for (int x = 0; x < w; x += 5) {
            const glm::dvec3 d = tracer.rayDirection(x + 0.5, y + 0.5, w, h);
            const glm::dvec3 world = glm::dvec3(0, 5, 0) + (5.0 / -d.y) * d;
            const glm::dvec3 p = world / 4.0;
            const Sample s = tracer.trace(x + 0.5, y + 0.5, w, h);
            ASSERT_TRUE(s.hit);
            expectNear(s.objectPoint, p, 1e-12);
            // Skip points within 1e-9 of a tile edge, where either colour is right.
            const glm::dvec3 q = p / 0.5;
            if (std::abs(q.x - std::round(q.x)) < 1e-9 || std::abs(q.z - std::round(q.z)) < 1e-9)
                continue;
            const int c = int(std::floor(q.x)) + int(std::floor(q.z));  // floor(0) = 0 for y
            const glm::dvec3 expected = m.vector(c % 2 == 0 ? "color0" : "color1");
            expectNear(s.color, expected, 1e-15);
            expectNear(glm::dvec3(glm::vec3(frame.at(x, y))), expected, 1e-7);
            EXPECT_EQ(frame.at(x, y).a, 1.0f);
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
    // Image orientation: top-left pixel sees world (-x, -z), bottom-right (+x, +z).
    const Sample topLeft = tracer.trace(0.5, 0.5, w, h),
                 bottomRight = tracer.trace(100.5, 100.5, w, h);
    EXPECT_LT(topLeft.worldPoint.x, 0.0);
    EXPECT_LT(topLeft.worldPoint.z, 0.0);
    EXPECT_GT(bottomRight.worldPoint.x, 0.0);
    EXPECT_GT(bottomRight.worldPoint.z, 0.0);
}

TEST(Reference, RayDirectionFollowsTheCameraConvention) {
    const Scene scene = parse(R"({"camera": {"position": [1, 2, 3], "target": [1, 2, -1],
                                  "fov": 90}, "objects": []})");
    const Tracer tracer = tracerOk(scene);
    // f = -z, r = +x, u = +y; t = tan(45 deg) = 1, aspect = 2.
    expectNear(tracer.rayDirection(100, 50, 200, 100), {0, 0, -1}, 1e-15);
    expectNear(tracer.rayDirection(0, 0, 200, 100), {-2, 1, -1}, 1e-15);
    expectNear(tracer.rayDirection(200, 100, 200, 100), {2, -1, -1}, 1e-15);
}

TEST(Reference, TransformedPlaneUsesObjectPointAndNormalMatrix) {
    // Scale (3, 1, 2) then rotate 90 degrees about x: object (ox, 0, oz) -> world
    // (3 ox, -2 oz, 0), and the normal +y -> +z (facing the camera at z = 5).
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5], "fov": 40},
        "objects": [{"mesh": "plane", "transform": {"scale": [3, 1, 2], "rotate": [90, 0, 0]},
                     "material": {"kind": "tiles", "size": 1, "colors": [[1, 1, 1], [1, 1, 1]]}}],
        "lights": [{"type": "directional", "direction": [0, 0, -1], "intensity": 0.5}],
        "ambient": [0.25, 0.25, 0.25]})");
    const Tracer tracer = tracerOk(scene);
    for (auto [px, py] :
         std::vector<std::pair<double, double>>{{20.5, 30.5}, {50.5, 50.5}, {70.25, 10.75}}) {
        const Sample s = tracer.trace(px, py, 101, 101);
        ASSERT_TRUE(s.hit);
        EXPECT_NEAR(s.worldPoint.z, 0.0, 1e-12);
        expectNear(s.objectPoint, {s.worldPoint.x / 3.0, 0.0, -s.worldPoint.y / 2.0}, 1e-12);
        expectNear(s.normal, {0, 0, 1}, 1e-12);
        expectNear(s.color, glm::dvec3(0.75), 1e-12);
    }
}

TEST(Reference, NonUniformScaleUsesTheInverseTransposeForNormals) {
    // A fine unit sphere scaled by (2, 1, 1) is (nearly) the ellipsoid x^2/4 + y^2 + z^2 = 1,
    // whose normal at q is normalize(q.x / 4, q.y, q.z). Transforming normals by the model matrix
    // instead would be off by O(1); the tessellation costs about 1e-3.
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 6], "fov": 40},
        "objects": [{"mesh": {"type": "sphere", "rings": 128, "segments": 256},
                     "transform": {"scale": [2, 1, 1]},
                     "material": {"kind": "tiles", "size": 10, "colors": [[1, 1, 1], [1, 1, 1]]}}]})");
    const Tracer tracer = tracerOk(scene);
    int checked = 0;
    for (int y = 10; y < 100; y += 10)
        for (int x = 5; x < 100; x += 10) {
            const Sample s = tracer.trace(x + 0.5, y + 0.5, 101, 101);
            if (!s.hit) continue;
            const glm::dvec3 q = s.worldPoint;
            expectNear(s.normal, glm::normalize(glm::dvec3(q.x / 4.0, q.y, q.z)), 2e-3,
                       std::to_string(x) + "," + std::to_string(y));
            EXPECT_NEAR(glm::length(s.normal), 1.0, 1e-12);
            ++checked;
        }
    EXPECT_GT(checked, 20);
}

// --- lighting ------------------------------------------------------------------------------

TEST(Reference, LambertSphereCentre) {
    // The ray through the image centre meets the unit sphere at (0, 0, 1), a mesh vertex
    // (ring 16 of 32, segment 48 of 64), so the shading normal is (0, 0, 1) to rounding.
    // Light travels along normalize(0, -1, -1): L = (0, 1, 1)/sqrt(2), n.L = 1/sqrt(2).
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5], "fov": 30},
        "objects": [{"mesh": "sphere",
                     "material": {"kind": "tiles", "size": 10,
                                  "colors": [[0.6, 0.5, 0.4], [0.6, 0.5, 0.4]]}}],
        "lights": [{"type": "directional", "direction": [0, -1, -1],
                    "color": [1, 0.5, 0.25], "intensity": 2}],
        "ambient": [0.1, 0.2, 0.3]})");
    const Tracer tracer = tracerOk(scene);
    const Sample s = tracer.trace(50.5, 50.5, 101, 101);
    ASSERT_TRUE(s.hit);
    EXPECT_NEAR(s.depth, 4.0, 1e-12);
    expectNear(s.normal, {0, 0, 1}, 1e-12);
    const glm::dvec3 albedo(0.6, 0.5, 0.4), ambient(0.1, 0.2, 0.3), e(2, 1, 0.5);
    expectNear(s.color, albedo * (ambient + e / std::sqrt(2.0)), 1e-9);
    Frame frame = renderOk(scene, {.width = 101, .height = 101});
    expectNear(glm::dvec3(glm::vec3(frame.at(50, 50))), s.color, 1e-7);

    // Light from behind the sphere: only ambient.
    Scene behind = scene;
    behind.lights[0].vector = {0, 0, 1};
    const Sample b = tracerOk(behind).trace(50.5, 50.5, 101, 101);
    expectNear(b.color, albedo * ambient, 1e-12);
}

TEST(Reference, PointLightFallsOffWithTheSquareOfDistance) {
    // Plane y = 0 seen from above; the centre ray hits the origin, normal +y.
    const std::string base = std::string("{") + kTopCamera + R"(,
        "objects": [{"mesh": "plane",
                     "material": {"kind": "tiles", "size": 1, "colors": [[0.5, 0.5, 0.5],
                                                                         [0.5, 0.5, 0.5]]}}],
        "lights": [{"type": "point", "position": )";
    {
        const Scene scene = parse(base + R"([0, 2, 0], "intensity": 3}]})");
        const Sample s = tracerOk(scene).trace(50.5, 50.5, 101, 101);
        ASSERT_TRUE(s.hit);
        expectNear(s.worldPoint, {0, 0, 0}, 1e-12);
        expectNear(s.color, glm::dvec3(0.5 * 3.0 / 4.0), 1e-9);  // n.L = 1, r^2 = 4
    }
    {
        const Scene scene = parse(base + R"([1, 2, 0], "intensity": 3}]})");
        const Sample s = tracerOk(scene).trace(50.5, 50.5, 101, 101);
        // L = (1, 2, 0)/sqrt(5): n.L = 2/sqrt(5), r^2 = 5.
        expectNear(s.color, glm::dvec3(0.5 * 3.0 * (2.0 / std::sqrt(5.0)) / 5.0), 1e-9);
    }
    {
        const Scene scene = parse(base + R"([0, -2, 0], "intensity": 3}]})");
        const Sample s = tracerOk(scene).trace(50.5, 50.5, 101, 101);
        expectNear(s.color, glm::dvec3(0.0), 1e-15);  // below the plane: n.L < 0
    }
}

// --- regions and background ----------------------------------------------------------------

TEST(Reference, HardStripesHaveRegionsSmoothStripesOne) {
    // Stripes along x, width 0.125 on the plane scaled by 4 (object x = world x / 4).
    const std::string text = std::string("{") + kTopCamera + R"(,
        "objects": [{"mesh": "plane", "transform": {"scale": 4},
                     "material": {"kind": "stripes", "axis": "x", "width": 0.125,
                                  "blend": "hard", "colors": [[0, 0, 0], [1, 1, 1]]}}],
        "ambient": [1, 1, 1], "environment": {"color": [0.3, 0.2, 0.1]}})";
    const int w = 64, h = 64;
    const Scene hard = parse(text);
    const Tracer tracer = tracerOk(hard);
    Frame frame = renderOk(hard, {.width = w, .height = h});
    // Walk along the centre row; wherever the object point crosses s = k * 0.125 the region and
    // the colour change, and nowhere else.
    int edges = 0;
    for (int x = 0; x + 1 < w; ++x) {
        const Sample a = tracer.trace(x + 0.5, 32.5, w, h), b = tracer.trace(x + 1.5, 32.5, w, h);
        ASSERT_TRUE(a.hit && b.hit);
        const bool crosses =
            std::floor(a.objectPoint.x / 0.125) != std::floor(b.objectPoint.x / 0.125);
        EXPECT_EQ(frame.region[32 * w + x] != frame.region[32 * w + x + 1], crosses) << x;
        EXPECT_EQ(frame.at(x, 32) != frame.at(x + 1, 32), crosses) << x;
        EXPECT_NE(frame.region[32 * w + x], kBackgroundRegion);
        edges += crosses;
    }
    EXPECT_GE(edges, 8);

    Scene smoothScene = hard;
    smoothScene.materials[0].options["blend"] = "smooth";
    Frame smoothFrame = renderOk(smoothScene, {.width = w, .height = h});
    std::set<uint32_t> ids;
    for (int x = 0; x < w; ++x) ids.insert(smoothFrame.region[32 * w + x]);
    EXPECT_EQ(ids.size(), 1u);
    EXPECT_EQ(*ids.begin(), hitRegion(0, 0, 0));
}

// Alpha is the coverage: the fraction of a pixel's k x k samples that see a surface, so a
// silhouette pixel with 4 x 4 samples has alpha n / 16, 0 < n < 16, and the hit count agrees
// with the samples traced one by one.
TEST(Reference, AlphaIsTheFractionOfSamplesThatSeeASurface) {
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5], "fov": 40},
        "objects": [{"mesh": "sphere", "transform": {"scale": 0.5},
                     "material": {"kind": "tiles", "size": 1, "colors": [[1, 0, 0], [0, 1, 0]]}}],
        "environment": {"color": [0.3, 0.2, 0.1]}})");
    const int w = 20, h = 15, k = 4;
    Frame frame = renderOk(scene, {.width = w, .height = h, .samplesPerAxis = k});
    auto tracer = Tracer::create(scene, nullptr, 1);
    ASSERT_TRUE(tracer) << tracer.error().message;
    int partial = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int hits = 0;
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i)
                    hits += tracer->trace(x + (i + 0.5) / k, y + (j + 0.5) / k, w, h, k).hit;
            EXPECT_EQ(frame.at(x, y).a, float(hits) / 16.0f) << x << ", " << y;
            partial += hits > 0 && hits < 16;
        }
    EXPECT_GT(partial, 0) << "no silhouette pixel: the test sees only 0 and 1";
}

TEST(Reference, BackgroundPixelsGetRegionZeroAndTheEnvironmentColour) {
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5], "fov": 40},
        "objects": [{"mesh": "sphere", "transform": {"scale": 0.5},
                     "material": {"kind": "tiles", "size": 1, "colors": [[1, 0, 0], [0, 1, 0]]}}],
        "ambient": [1, 1, 1], "environment": {"color": [0.3, 0.2, 0.1]}})");
    Frame frame = renderOk(scene, {.width = 40, .height = 30});
    ASSERT_TRUE(frame.hasRegions());
    for (auto [x, y] :
         std::vector<std::pair<int, int>>{{0, 0}, {39, 0}, {0, 29}, {39, 29}, {2, 15}}) {
        EXPECT_EQ(frame.region[y * 40 + x], kBackgroundRegion);
        // The background's colour, and alpha 0: no surface covers it (coverage alpha).
        EXPECT_EQ(frame.at(x, y), glm::vec4(0.3f, 0.2f, 0.1f, 0.0f));
    }
    EXPECT_NE(frame.region[15 * 40 + 20], kBackgroundRegion);
    EXPECT_EQ(frame.at(20, 15).a, 1.0f);
    for (uint32_t id : frame.region) EXPECT_LT(id, 1u << 24);
}

TEST(Reference, HitRegionsAreInRangeAndDistinguishObjectsAndGroups) {
    std::set<uint32_t> ids;
    for (uint32_t object = 0; object < 8; ++object)
        for (uint32_t group = 0; group < 6; ++group)
            for (uint32_t m = 0; m < 8; ++m) {
                const uint32_t id = hitRegion(object, group, m);
                EXPECT_GE(id, 1u);
                EXPECT_LT(id, kMixedRegion);
                ids.insert(id);
            }
    EXPECT_EQ(ids.size(), 8u * 6u * 8u);
}

TEST(Reference, CubeFacesAreSeparateRegions) {
    // A cube seen corner-on shows three faces (three groups): three hit regions (smooth
    // stripes have a single material region).
    const Scene scene = parse(R"({"camera": {"position": [4, 4, 4], "fov": 40},
        "objects": [{"mesh": "cube",
                     "material": {"kind": "stripes", "width": 1, "blend": "smooth",
                                  "colors": [[1, 1, 1], [0, 0, 0]]}}],
        "ambient": [1, 1, 1]})");
    Frame frame = renderOk(scene, {.width = 64, .height = 64});
    std::set<uint32_t> ids(frame.region.begin(), frame.region.end());
    ids.erase(kBackgroundRegion);
    EXPECT_EQ(ids.size(), 3u);
}

// --- clipping, threads, supersampling ------------------------------------------------------

TEST(Reference, NearAndFarPlanesClip) {
    // A unit sphere at depth 4 (front) .. 6 (back), lit from the camera side.
    auto scene = [](double nearPlane, double farPlane) {
        return parse(R"({"camera": {"position": [0, 0, 5], "fov": 30, "near": )" +
                     std::to_string(nearPlane) + R"(, "far": )" + std::to_string(farPlane) + R"(},
            "objects": [{"mesh": "sphere",
                         "material": {"kind": "tiles", "size": 10, "colors": [[1, 1, 1], [1, 1, 1]]}}],
            "lights": [{"type": "directional", "direction": [0, 0, -1]}],
            "ambient": [0.25, 0.25, 0.25], "environment": {"color": [0, 0, 1]}})");
    };
    auto centre = [](const Scene& s) { return tracerOk(s).trace(50.5, 50.5, 101, 101); };
    const Sample front = centre(scene(3.9, 10));
    ASSERT_TRUE(front.hit);
    EXPECT_NEAR(front.depth, 4.0, 1e-12);
    expectNear(front.color, glm::dvec3(1.25), 1e-9);
    // Near cuts the front: the back face (two-sided) at depth 6 shows, its normal faces away.
    const Sample back = centre(scene(4.5, 10));
    ASSERT_TRUE(back.hit);
    EXPECT_NEAR(back.depth, 6.0, 1e-12);
    expectNear(back.normal, {0, 0, -1}, 1e-12);
    expectNear(back.color, glm::dvec3(0.25), 1e-9);
    // Both cut: background.
    const Sample none = centre(scene(6.5, 10));
    EXPECT_FALSE(none.hit);
    expectNear(none.color, {0, 0, 1}, 0.0);
    // Far before the sphere: background.
    EXPECT_FALSE(centre(scene(0.5, 3.9)).hit);
    // Far between the front and the back: the front.
    EXPECT_NEAR(centre(scene(0.5, 5.0)).depth, 4.0, 1e-12);
}

const char* kSphereScene = R"({"camera": {"position": [0.3, 0.8, 3], "fov": 50},
    "objects": [{"mesh": {"type": "sphere", "rings": 32, "segments": 64},
                 "transform": {"rotate": [10, 20, 30]},
                 "material": {"kind": "stripes", "axis": [1, 1, 0], "width": 0.2, "blend": "hard",
                              "colors": [[0.9, 0.1, 0.1], [0.1, 0.1, 0.9]]}},
                {"mesh": "plane", "transform": {"translate": [0, -1, 0], "scale": 3},
                 "material": {"kind": "tiles", "size": 0.25, "colors": [[1, 1, 1], [0.1, 0.1, 0.1]]}}],
    "lights": [{"type": "directional", "direction": [-1, -1, -1]},
               {"type": "point", "position": [2, 2, 2], "intensity": 4}],
    "ambient": [0.05, 0.05, 0.05], "environment": {"color": [0.2, 0.3, 0.4]}})";

TEST(Reference, ThreadCountDoesNotChangeABit) {
    const Scene scene = parse(kSphereScene);
    Frame one = renderOk(scene, {.width = 96, .height = 72, .samplesPerAxis = 2, .threads = 1});
    for (int threads : {2, 7}) {
        Frame many =
            renderOk(scene, {.width = 96, .height = 72, .samplesPerAxis = 2, .threads = threads});
        ASSERT_EQ(many.rgba.size(), one.rgba.size());
        EXPECT_EQ(
            std::memcmp(many.rgba.data(), one.rgba.data(), one.rgba.size() * sizeof(glm::vec4)), 0);
        EXPECT_EQ(many.region, one.region);
    }
}

TEST(Reference, SupersamplingAveragesTheSubSamples) {
    // Sub-sample (i, j) of pixel (x, y) at k = 2 sits at (x + (i+0.5)/2, y + (j+0.5)/2): exactly
    // the centre of pixel (2x+i, 2y+j) of a 2W x 2H image (same aspect, same ndc).
    const Scene scene = parse(kSphereScene);
    const int w = 40, h = 30;
    Frame fine = renderOk(scene, {.width = 2 * w, .height = 2 * h});
    Frame coarse = renderOk(scene, {.width = w, .height = h, .samplesPerAxis = 2});
    int mixed = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            glm::dvec4 sum(0.0);
            std::set<uint32_t> ids;
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i) {
                    sum += glm::dvec4(fine.at(2 * x + i, 2 * y + j));
                    ids.insert(fine.region[size_t(2 * y + j) * 2 * w + 2 * x + i]);
                }
            const glm::dvec4 expected = sum / 4.0;
            const glm::dvec4 actual(coarse.at(x, y));
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], 2e-7) << x << "," << y;
            const uint32_t id = coarse.region[size_t(y) * w + x];
            EXPECT_EQ(id, ids.size() == 1 ? *ids.begin() : kMixedRegion) << x << "," << y;
            mixed += id == kMixedRegion;
        }
    }
    EXPECT_GT(mixed, 0);  // the stripes and silhouettes make some
}

TEST(Reference, HalfCoveredPixelAveragesObjectAndBackground) {
    // A plane facing the camera covering world x in [0, 2]: its edge x = 0 splits the single
    // pixel of a 1x1 image, so with k = 2 two samples see the plane (colour = ambient) and two
    // the background: the mean, and a mixed region.
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5], "fov": 40},
        "objects": [{"mesh": "plane", "transform": {"translate": [1, 0, 0], "rotate": [90, 0, 0]},
                     "material": {"kind": "tiles", "size": 10, "colors": [[1, 1, 1], [1, 1, 1]]}}],
        "ambient": [0.8, 0.6, 0.4], "environment": {"color": [0.2, 0.2, 0.2]}})");
    Frame frame = renderOk(scene, {.width = 1, .height = 1, .samplesPerAxis = 2});
    expectNear(glm::dvec3(glm::vec3(frame.at(0, 0))), {0.5, 0.4, 0.3}, 1e-7);
    EXPECT_EQ(frame.region[0], kMixedRegion);
}

// Its time is printed, not asserted: speed is for benchmarks, never for timed tests (a 2 s limit
// failed under ASan on a loaded 2-core machine).
TEST(Reference, RendersA64x32SphereWithoutCracks) {
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 3]},
        "objects": [{"mesh": {"type": "sphere", "rings": 32, "segments": 64},
                     "material": {"kind": "tiles", "size": 0.2, "colors": [[1, 1, 1], [0, 0, 0]]}}],
        "lights": [{"type": "directional", "direction": [0, 0, -1]}]})");
    const auto start = std::chrono::steady_clock::now();
    Frame frame = renderOk(scene, {.width = 320, .height = 240});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("320x240 sphere(32,64): %.3f s\n", seconds);
    // No cracks: every pixel well inside the silhouette (angular radius asin(1/3)) is a hit.
    const Tracer tracer = tracerOk(scene);
    const double limit = 0.95 * std::tan(std::asin(1.0 / 3.0));
    int inside = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) {
            const glm::dvec3 d = tracer.rayDirection(x + 0.5, y + 0.5, 320, 240);
            if (std::hypot(d.x, d.y) > limit) continue;
            ++inside;
            EXPECT_NE(frame.region[size_t(y) * 320 + x], kBackgroundRegion) << x << "," << y;
        }
    EXPECT_GT(inside, 10000);
}

// --- environment ---------------------------------------------------------------------------

Frame twoTexelImage() {
    Frame image(2, 1);
    image.at(0, 0) = {1.0f, 0.0f, 0.25f, 1.0f};  // A
    image.at(1, 0) = {0.0f, 1.0f, 0.75f, 1.0f};  // B
    return image;
}

TEST(ReferenceEnvironment, LatLongCoordinates) {
    const glm::dvec2 forward = latLongCoordinates({0, 0, -1});
    EXPECT_NEAR(forward.x, 0.5, 1e-15);
    EXPECT_NEAR(forward.y, 0.5, 1e-15);
    EXPECT_NEAR(latLongCoordinates({-1, 0, 0}).x, 0.25, 1e-15);
    EXPECT_NEAR(latLongCoordinates({1, 0, 0}).x, 0.75, 1e-15);
    EXPECT_NEAR(latLongCoordinates({0, 3, 0}).y, 0.0, 1e-15);  // not unit: normalised first
    EXPECT_NEAR(latLongCoordinates({0, -1, 0}).y, 1.0, 1e-15);
    EXPECT_NEAR(latLongCoordinates({-1, 0, 1}).x, 0.125, 1e-15);
}

TEST(ReferenceEnvironment, BilinearRepeatInUClampInV) {
    const Frame image = twoTexelImage();
    const glm::dvec3 a(1, 0, 0.25), b(0, 1, 0.75);
    expectNear(sampleLatLong(image, 0.25, 0.5), a, 0.0);  // texel centres: exact
    expectNear(sampleLatLong(image, 0.75, 0.5), b, 0.0);
    expectNear(sampleLatLong(image, 0.5, 0.5), 0.5 * (a + b), 1e-15);
    // u = 0.125: x = -0.25, i0 = -1 wraps to texel 1 (B) with weight 0.75... no: alpha = 0.75
    // weighs i1 = 0 (A), so 0.25 B + 0.75 A; u = 0.875 is the mirror case across u = 1.
    expectNear(sampleLatLong(image, 0.125, 0.5), 0.25 * b + 0.75 * a, 1e-15);
    expectNear(sampleLatLong(image, 0.875, 0.5), 0.75 * b + 0.25 * a, 1e-15);
    expectNear(sampleLatLong(image, 0.0, 0.0), 0.5 * (a + b), 1e-15);
    expectNear(sampleLatLong(image, 1.25, 1.0), a, 0.0);  // repeats; v clamps

    Frame column(1, 2);  // rows: top C, bottom D; CLAMP_TO_EDGE in v
    column.at(0, 0) = {0.5f, 0.5f, 0.5f, 1.0f};
    column.at(0, 1) = {1.0f, 0.0f, 0.0f, 1.0f};
    expectNear(sampleLatLong(column, 0.3, 0.0), {0.5, 0.5, 0.5}, 0.0);
    expectNear(sampleLatLong(column, 0.3, 0.1), {0.5, 0.5, 0.5}, 0.0);  // y = -0.3: clamped
    expectNear(sampleLatLong(column, 0.3, 0.5), {0.75, 0.25, 0.25}, 1e-15);
    expectNear(sampleLatLong(column, 0.3, 0.875), {1.0, 0.0, 0.0}, 0.0);
}

TEST(ReferenceEnvironment, BackgroundUsesTheImageTimesIntensity) {
    // Any existing file will do as the image path (the loader checks it exists); the pixels come
    // from Options::environment.
    Scene scene = parse(R"({"camera": {"position": [0, 0, 0], "target": [-1, 0, 0]},
                            "objects": [], "environment": {"color": [9, 9, 9], "intensity": 2}})");
    scene.environment.image = "env.exr";
    const Frame image = twoTexelImage();
    const glm::dvec3 a(1, 0, 0.25), b(0, 1, 0.75);
    auto look = [&](const glm::dvec3& target) {
        Scene s = scene;
        s.camera.target = target;
        Frame frame = renderOk(s, {.width = 1, .height = 1, .environment = &image});
        EXPECT_EQ(frame.region[0], kBackgroundRegion);
        EXPECT_EQ(frame.at(0, 0).a, 0.0f);  // the environment is background: no coverage
        return glm::dvec3(glm::vec3(frame.at(0, 0)));
    };
    expectNear(look({-1, 0, 0}), 2.0 * a, 1e-6);                      // u = 0.25
    expectNear(look({1, 0, 0}), 2.0 * b, 1e-6);                       // u = 0.75
    expectNear(look({0, 0, -1}), (a + b), 1e-6);                      // u = 0.5: the mean, times 2
    expectNear(look({-1, 0, 1}), 2.0 * (0.25 * b + 0.75 * a), 1e-6);  // across u = 0

    // The image is named but not given: an error, not the flat colour.
    EXPECT_FALSE(render(scene, {.width = 1, .height = 1}).ok());
}

// --- errors --------------------------------------------------------------------------------

TEST(Reference, UnknownMaterialKindIsAnError) {
    Scene scene = parse(R"({"camera": {"position": [0, 0, 5]},
        "objects": [{"mesh": "cube",
                     "material": {"kind": "tiles", "size": 1, "colors": [[1, 1, 1], [1, 1, 1]]}}]})");
    ASSERT_TRUE(render(scene, {.width = 4, .height = 4}).ok());
    MaterialDesc nope;
    nope.kind = "nope";
    nope.name = "hand-built";
    scene.materials[0] = nope;
    Result<Frame> frame = render(scene, {.width = 4, .height = 4});
    ASSERT_FALSE(frame.ok());
    EXPECT_NE(frame.error().message.find("nope"), std::string::npos) << frame.error().message;
}

TEST(Reference, BadOptionsAreErrors) {
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 5]}, "objects": []})");
    EXPECT_FALSE(render(scene, {.width = 0, .height = 4}).ok());
    EXPECT_FALSE(render(scene, {.width = 4, .height = 4, .samplesPerAxis = 0}).ok());
    EXPECT_FALSE(render(scene, {.width = 4, .height = 4, .threads = -1}).ok());
    Scene noMesh = parse(R"({"camera": {"position": [0, 0, 5]},
        "objects": [{"mesh": "cube",
                     "material": {"kind": "tiles", "size": 1, "colors": [[1, 1, 1], [1, 1, 1]]}}]})");
    noMesh.objects[0].mesh = nullptr;
    EXPECT_FALSE(render(noMesh, {.width = 4, .height = 4}).ok());
}

}  // namespace
}  // namespace texmap::reference

namespace texmap::reference {
namespace {

// Bounds: equal to the value away from discontinuities, containing it everywhere, and spanning
// both sides of an edge that passes within positionTolerance of a sample.
TEST(ReferenceBounds, SpanBothSidesOnlyNearDiscontinuities) {
    const Scene scene =
        parseScene(R"({"camera": {"position": [0, 5, 0.001], "target": [0, 0, 0], "fov": 40},
        "objects": [{"mesh": "plane", "transform": {"scale": 4},
                     "material": {"kind": "stripes", "axis": "x", "width": 0.25,
                                  "blend": "hard", "colors": [[0, 0, 0], [1, 1, 1]]}}],
        "ambient": [1, 1, 1]})",
                   "bounds.json")
            .value();
    for (double tolerance : {4.0 / 256.0, 0.5}) {
        Options options;
        options.width = 48;
        options.height = 48;
        options.positionTolerance = tolerance;
        auto frame = render(scene, options);
        ASSERT_TRUE(frame) << frame.error().message;
        ASSERT_TRUE(frame->hasBounds());
        int spanning = 0;
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 48; ++x) {
                const size_t i = size_t(y) * 48 + x;
                bool uniform = true;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = std::clamp(x + dx, 0, 47), ny = std::clamp(y + dy, 0, 47);
                        uniform =
                            uniform && frame->region[size_t(ny) * 48 + nx] == frame->region[i];
                    }
                for (int c = 0; c < 3; ++c) {
                    EXPECT_LE(frame->lower[i][c], frame->rgba[i][c]);
                    EXPECT_GE(frame->upper[i][c], frame->rgba[i][c]);
                    if (uniform) {
                        EXPECT_EQ(frame->lower[i][c], frame->upper[i][c]) << x << "," << y;
                    }
                }
                spanning += frame->upper[i].r - frame->lower[i].r > 0.5f;
            }
        // The edges are about 13 pixels apart, so each row has 3 or 4: half a pixel of tolerance
        // catches about one pixel per edge per row, 2^-6 almost none.
        if (tolerance == 0.5) {
            EXPECT_GT(spanning, 48 * 2);
        } else {
            EXPECT_LT(spanning, 48 * 2);
        }
    }
    Options none;
    none.width = none.height = 8;
    none.positionTolerance = 0.0;
    none.footprintBounds = false;
    EXPECT_FALSE(render(scene, none)->hasBounds());
}

}  // namespace
}  // namespace texmap::reference
