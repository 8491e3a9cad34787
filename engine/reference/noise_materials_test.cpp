// Tests of the CPU reference's noise materials (noise, marble, wood, mottled), their footprint by
// ray differentials and the baked strategy, against hand evaluations of the formulas in
// engine/core/materials/noise_family.h with perlinNoise / fbm / turbulence called directly.
// Tolerances: 1e-12 where the same double operations are repeated by hand (only the order of a
// few additions can differ), 1e-9 relative for the footprint geometry, float precision for frames.
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>

#include "core/scene.h"
#include "materials.h"
#include "noise.h"
#include "reference.h"

namespace texmap::reference {
namespace {

Scene parse(const std::string& json) {
    Result<Scene> scene = parseScene(json, "noise_test.json");
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
    return scene.ok() ? std::move(scene).value() : Scene{};
}

Tracer tracerOk(const Scene& scene) {
    Result<Tracer> tracer = Tracer::create(scene, nullptr, 2);
    if (!tracer.ok()) ADD_FAILURE() << tracer.error().message;
    return std::move(tracer).value();
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                const std::string& what = "") {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

glm::dvec3 mixColor(const glm::dvec3& a, const glm::dvec3& b, double t) {
    return (1.0 - t) * a + t * b;
}

// The camera straight above the origin looking down -y at distance 5, fov 60 (image x = +x,
// image down = +z), over the plane y = 0 scaled by 4 (world [-4, 4]^2) carrying `material`.
std::string planeScene(const std::string& material, const std::string& scale = "4",
                       const std::string& extra = "") {
    return R"({"camera": {"position": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1],
                          "fov": 60},
               "objects": [{"mesh": "plane", "transform": {"scale": )" +
           scale + R"(}, "material": )" + material + R"(}],
               "ambient": [1, 1, 1])" +
           extra + "}";
}

// The material as the scene loader builds it (so the parameter names are the real ones).
MaterialDesc parsedMaterial(const std::string& material) {
    const Scene scene = parse(planeScene(material));
    EXPECT_EQ(scene.materials.size(), 1u);
    return scene.materials.empty() ? MaterialDesc{} : scene.materials[0];
}

const NoiseTables& tables0() {
    static const NoiseTables t = makeNoiseTables(0);
    return t;
}

MaterialInputs inputs0() {
    return {&tables0(), nullptr};
}

const glm::dvec3 kC0(0.1, 0.2, 0.3), kC1(0.9, 0.6, 0.4), kC2(0.3, 0.8, 0.1);

const std::vector<glm::dvec3> kPoints = {{0.1, 0.2, 0.3},     {-0.77, 0.05, 1.3}, {2.5, -1.25, 0.0},
                                         {0.013, 0.4, -0.66}, {3.3, 2.2, 1.1},    {-5.1, 0.0, 7.9}};

// --- per-fragment colours against the formulas ------------------------------------------------

TEST(NoiseMaterials, NoiseKindFollowsTheFormulaForEachField) {
    for (const char* field : {"noise", "fbm", "turbulence"}) {
        for (const char* weight : {"hermite", "quintic"}) {
            const MaterialDesc m = parsedMaterial(
                std::string(R"({"kind": "noise", "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]],
                    "scale": 3, "offset": [0.5, -1.25, 7], "octaves": 5, "lacunarity": 2.1,
                    "gain": 0.45, "field": ")") +
                field + R"(", "weight": ")" + weight + R"("})");
            const FractalParams f{
                5, 2.1, 0.45,
                std::string(weight) == "quintic" ? NoiseWeight::Quintic : NoiseWeight::Hermite};
            for (const glm::dvec3& p : kPoints) {
                // A footprint that fades some octaves (scale * 0.01 = 0.03: about 4 octaves).
                const SurfaceHit hit{p, {0.01, 0, 0}, {0, 0.004, 0.003}};
                const double footprint = 3.0 * 0.01;
                const glm::dvec3 q = 3.0 * p + glm::dvec3(0.5, -1.25, 7);
                double t;
                if (std::string(field) == "noise")
                    t = 0.5 + 0.5 * perlinNoise(tables0(), q, f.weight);
                else if (std::string(field) == "fbm")
                    t = 0.5 + 0.5 * fbm(tables0(), q, f, footprint);
                else
                    t = turbulence(tables0(), q, f, footprint);
                const glm::dvec3 expected = mixColor(kC0, kC1, std::clamp(t, 0.0, 1.0));
                expectNear(materialAlbedo(m, hit, inputs0()), expected, 1e-12,
                           std::string(field) + " " + weight);
                EXPECT_EQ(materialRegion(m, hit, inputs0()), 0u);
            }
        }
    }
}

TEST(NoiseMaterials, FootprintIsScaleTimesTheLongerDifferential) {
    const MaterialDesc m = parsedMaterial(R"({"kind": "noise", "scale": 2, "octaves": 8})");
    const FractalParams f = noiseFractalParams(m);
    const glm::dvec3 p(0.31, -0.2, 0.77), q = 2.0 * p;
    // |dPdy| = 0.05 > |dPdx| = 0.02: footprint = 2 * 0.05.
    const SurfaceHit hit{p, {0.02, 0, 0}, {0, 0.03, 0.04}};
    const double t = 0.5 + 0.5 * fbm(tables0(), q, f, 0.1);
    expectNear(materialAlbedo(m, hit, inputs0()),
               mixColor(m.vector("color0"), m.vector("color1"), t), 1e-12);
    // Zero differentials: no clamp (all 8 octaves).
    const double full = 0.5 + 0.5 * fbm(tables0(), q, f, 0.0);
    expectNear(materialAlbedo(m, SurfaceHit{p}, inputs0()),
               mixColor(m.vector("color0"), m.vector("color1"), full), 1e-12);
}

TEST(NoiseMaterials, MarbleTwoAndThreeColourRamps) {
    const std::string common = R"("kind": "marble", "scale": 2, "offset": [1, 2, 3],
        "axis": [1, 1, 0], "frequency": 5, "amplitude": 3, "octaves": 4)";
    const MaterialDesc two =
        parsedMaterial("{" + common + R"(, "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]]})");
    const MaterialDesc three = parsedMaterial(
        "{" + common + R"(, "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4], [0.3, 0.8, 0.1]]})");
    EXPECT_EQ(two.scalar("colorCount"), 2.0);
    EXPECT_EQ(three.scalar("colorCount"), 3.0);
    EXPECT_EQ(two.option("field"), "turbulence");
    const FractalParams f{4, 2.0, 0.5, NoiseWeight::Hermite};
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 0));
    std::set<int> halves;
    for (const glm::dvec3& p : kPoints) {
        const SurfaceHit hit{p, {0.003, 0, 0}, {0, 0, 0.003}};
        const double turb = turbulence(tables0(), 2.0 * p + glm::dvec3(1, 2, 3), f, 2.0 * 0.003);
        const double v = std::sin(5.0 * glm::dot(p, axis) + 3.0 * turb), t = 0.5 * (1.0 + v);
        expectNear(materialAlbedo(two, hit, inputs0()), mixColor(kC0, kC1, t), 1e-12);
        const glm::dvec3 ramp =
            t <= 0.5 ? mixColor(kC0, kC1, 2.0 * t) : mixColor(kC1, kC2, 2.0 * t - 1.0);
        expectNear(materialAlbedo(three, hit, inputs0()), ramp, 1e-12);
        EXPECT_EQ(materialRegion(three, hit, inputs0()), 0u);
        halves.insert(t <= 0.5);
    }
    EXPECT_EQ(halves.size(), 2u);  // both halves of the ramp were exercised

    // amplitude 0: v = sin(frequency s) exactly, so the ramp's key points are known.
    const MaterialDesc plain = parsedMaterial(
        R"({"kind": "marble", "axis": "x", "frequency": 1, "amplitude": 0,
            "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4], [0.3, 0.8, 0.1]]})");
    const double pi = std::numbers::pi;
    expectNear(materialAlbedo(plain, SurfaceHit{{-pi / 2, 0.3, 0}}, inputs0()), kC0, 1e-15);
    expectNear(materialAlbedo(plain, SurfaceHit{{0.0, 0.3, 0}}, inputs0()), kC1, 1e-15);
    expectNear(materialAlbedo(plain, SurfaceHit{{pi / 2, 0.3, 0}}, inputs0()), kC2, 1e-15);
    // sin(pi/6) = 1/2: t = 3/4, halfway from c1 to c2.
    expectNear(materialAlbedo(plain, SurfaceHit{{pi / 6, 0.3, 0}}, inputs0()), 0.5 * (kC1 + kC2),
               1e-15);
}

TEST(NoiseMaterials, WoodRingsAndRegionIds) {
    // amplitude 0: x = frequency r, the ring index floor(8 r) changes exactly at r = k / 8.
    const MaterialDesc rings = parsedMaterial(
        R"({"kind": "wood", "axis": "y", "frequency": 8, "amplitude": 0,
            "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]]})");
    for (int k = 1; k < 6; ++k) {
        const double edge = k / 8.0;
        // The point (r, y, 0) is at distance r from the y axis for any y.
        const SurfaceHit before{{edge - 1e-9, 3.0, 0}}, after{{edge + 1e-9, -2.0, 0}};
        EXPECT_EQ(materialRegion(rings, before, inputs0()), foldToUint32(k - 1)) << k;
        EXPECT_EQ(materialRegion(rings, after, inputs0()), foldToUint32(k)) << k;
        expectNear(materialAlbedo(rings, before, inputs0()), kC1, 1e-7);  // t -> 1
        expectNear(materialAlbedo(rings, after, inputs0()), kC0, 1e-7);   // t -> 0
        const SurfaceHit inside{{0.0, 0.5, edge + 1.0 / 32.0}};           // t = 1/4
        EXPECT_EQ(materialRegion(rings, inside, inputs0()), foldToUint32(k));
        expectNear(materialAlbedo(rings, inside, inputs0()), mixColor(kC0, kC1, 0.25), 1e-12);
    }

    // With fbm: region = floor(frequency r + amplitude f), colour = mix(c0, c1, fract(...)).
    const MaterialDesc m = parsedMaterial(
        R"({"kind": "wood", "axis": [0, 0, 2], "frequency": 6, "amplitude": 0.8, "scale": 1.5,
            "octaves": 3, "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]]})");
    const FractalParams f{3, 2.0, 0.5, NoiseWeight::Hermite};
    std::set<uint32_t> seen;
    int changes = 0;
    uint32_t previous = 0;
    for (int i = 0; i <= 400; ++i) {
        const glm::dvec3 p(0.3 + i * 0.004, -0.2 + i * 0.001, 5.0);  // axis z: r = |(x, y)|
        const double x = 6.0 * std::hypot(p.x, p.y) + 0.8 * fbm(tables0(), 1.5 * p, f, 0.0);
        const uint32_t region = materialRegion(m, SurfaceHit{p}, inputs0());
        EXPECT_EQ(region, foldToUint32(int64_t(std::floor(x)))) << i;
        expectNear(materialAlbedo(m, SurfaceHit{p}, inputs0()),
                   mixColor(kC0, kC1, x - std::floor(x)), 1e-12);
        if (i > 0 && region != previous) ++changes;
        previous = region;
        seen.insert(region);
    }
    EXPECT_GE(changes, 5);
    EXPECT_GE(seen.size(), 5u);
}

TEST(NoiseMaterials, MottledHardStepRegionsAndSmoothStep) {
    const std::string common = R"("kind": "mottled", "threshold": 0.05, "octaves": 4,
        "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]], "field": "fbm")";
    const MaterialDesc hard = parsedMaterial("{" + common + R"(, "softness": 0})");
    const MaterialDesc soft = parsedMaterial("{" + common + R"(, "softness": 0.1})");
    const FractalParams f{4, 2.0, 0.5, NoiseWeight::Hermite};
    int above = 0, below = 0, between = 0;
    for (int i = 0; i < 200; ++i) {
        const glm::dvec3 p(0.037 * i, 0.5 - 0.011 * i, 0.25);
        const double value = fbm(tables0(), 4.0 * p, f, 0.0);  // default scale 4
        const bool on = value > 0.05;
        EXPECT_EQ(materialAlbedo(hard, SurfaceHit{p}, inputs0()), on ? kC1 : kC0) << i;
        EXPECT_EQ(materialRegion(hard, SurfaceHit{p}, inputs0()), on ? 1u : 0u) << i;
        (on ? above : below) += 1;
        const double s = std::clamp((value - (0.05 - 0.1)) / 0.2, 0.0, 1.0);
        expectNear(materialAlbedo(soft, SurfaceHit{p}, inputs0()),
                   mixColor(kC0, kC1, s * s * (3.0 - 2.0 * s)), 1e-12);
        EXPECT_EQ(materialRegion(soft, SurfaceHit{p}, inputs0()), 0u);
        between += s > 0.0 && s < 1.0;
    }
    EXPECT_GT(above, 10);
    EXPECT_GT(below, 10);
    EXPECT_GT(between, 10);
}

TEST(NoiseMaterials, LargeOffsetIsPeriodic) {
    // q = scale p + offset. Offset 1e6 with p shifted by -64 / scale gives q + 999936 = q + 256 *
    // 3906: the same noise (period 256). Dyadic points keep q exact, so the only difference left
    // is the reduction inside the noise.
    for (const char* kind : {"noise", "mottled"}) {
        const std::string common = std::string(R"("kind": ")") + kind +
                                   R"(", "scale": 4, "octaves": 6)" +
                                   (std::string(kind) == "mottled" ? R"(, "softness": 0.2)" : "");
        const MaterialDesc zero = parsedMaterial("{" + common + "}");
        const MaterialDesc big = parsedMaterial("{" + common + R"(, "offset": [1e6, 1e6, 1e6]})");
        MaterialDesc naive = big;
        naive.options["rebase"] = "false";  // the GPU's naive float offset; the reference is exact
        for (const glm::dvec3& p :
             std::vector<glm::dvec3>{{0.3125, -0.75, 0.0625}, {1.5, 2.25, -3.125}, {-0.5, 0, 0}}) {
            const SurfaceHit a{p, {0.001953125, 0, 0}, {0, 0, 0.001953125}};
            const SurfaceHit b{p - 16.0, a.dPdx, a.dPdy};  // 4 * 16 = 64
            const glm::dvec3 expected = materialAlbedo(zero, a, inputs0());
            expectNear(materialAlbedo(big, b, inputs0()), expected, 1e-9, kind);
            expectNear(materialAlbedo(naive, b, inputs0()), expected, 1e-9, kind);
        }
    }
}

// --- footprint by ray differentials ----------------------------------------------------------

TEST(NoiseMaterials, FootprintOfAPlaneFacingTheCameraIsThePixelSize) {
    // The plane y = 0 at distance 5, fov 60, 101 x 101 pixels: one pixel is 2 * 5 * tan(30 deg) /
    // 101 world units everywhere on the plane (it is parallel to the image plane), so in object
    // units (scale [4, 1, 2]) dP/dx = (size / 4, 0, 0) and dP/dy = (0, 0, size / 2) (image down is
    // +z). At k samples per axis the grid step is 1/k pixel.
    const Scene scene = parse(planeScene(R"({"kind": "noise"})", "[4, 1, 2]"));
    const Tracer tracer = tracerOk(scene);
    const double size = 2.0 * 5.0 * std::tan(std::numbers::pi / 6.0) / 101.0;
    for (int k : {1, 2, 3}) {
        for (auto [px, py] : std::vector<std::pair<double, double>>{
                 {50.5, 50.5}, {3.25, 30.75}, {99.5, 60.5}, {17.0, 42.0}}) {
            const Sample s = tracer.trace(px, py, 101, 101, k);
            ASSERT_TRUE(s.hit);
            EXPECT_NEAR(s.dPdx.x, size / 4.0 / k, 1e-9 * size / 4.0 / k) << k;
            EXPECT_NEAR(s.dPdy.z, size / 2.0 / k, 1e-9 * size / 2.0 / k) << k;
            EXPECT_NEAR(s.dPdx.y, 0.0, 1e-15);
            EXPECT_NEAR(s.dPdx.z, 0.0, 1e-12 * size);
            EXPECT_NEAR(s.dPdy.x, 0.0, 1e-12 * size);
            EXPECT_NEAR(s.dPdy.y, 0.0, 1e-15);
        }
    }
    // Without differentials: no footprint.
    const Sample plain = tracer.traceDirection(tracer.rayDirection(50.5, 50.5, 101, 101));
    EXPECT_EQ(plain.dPdx, glm::dvec3(0.0));
    EXPECT_EQ(plain.dPdy, glm::dvec3(0.0));
}

TEST(NoiseMaterials, FootprintOfATiltedPlaneFollowsTheRayPlaneIntersection) {
    // Camera at the origin looking down -z at the plane z = -3 + 0.5 x (plane mesh rotated): the
    // footprint is the offset between the hit points of the rays through (px, py) and
    // (px + 1, py), each intersected by hand with the infinite plane.
    const Scene scene = parse(R"({"camera": {"position": [0, 0, 0], "target": [0, 0, -1],
        "fov": 50}, "objects": [{"mesh": "plane",
        "transform": {"translate": [0, 0, -3], "rotate": [90, 26.56505117707799, 0], "scale": 3},
        "material": {"kind": "noise"}}], "ambient": [1, 1, 1]})");
    const Tracer tracer = tracerOk(scene);
    const glm::dmat4 model = scene.objects[0].model;
    const glm::dvec3 normal =
        glm::normalize(glm::transpose(glm::inverse(glm::dmat3(model))) * glm::dvec3(0, 1, 0));
    const glm::dvec3 origin(model[3]);  // a point of the plane
    auto hitPoint = [&](const glm::dvec3& d) {
        return (glm::dot(normal, origin) / glm::dot(normal, d)) * d;
    };
    for (auto [px, py] : std::vector<std::pair<double, double>>{{32.5, 24.5}, {10.25, 40.0}}) {
        const Sample s = tracer.trace(px, py, 64, 48, 2);
        ASSERT_TRUE(s.hit);
        const glm::dvec3 p = hitPoint(tracer.rayDirection(px, py, 64, 48));
        const glm::dvec3 wx = hitPoint(tracer.rayDirection(px + 0.5, py, 64, 48)) - p;
        const glm::dvec3 wy = hitPoint(tracer.rayDirection(px, py + 0.5, 64, 48)) - p;
        const glm::dmat3 inverse = glm::inverse(glm::dmat3(model));
        expectNear(s.dPdx, inverse * wx, 1e-9 * glm::length(inverse * wx));
        expectNear(s.dPdy, inverse * wy, 1e-9 * glm::length(inverse * wy));
        EXPECT_GT(std::abs(glm::length(s.dPdx) - glm::length(s.dPdy)), 1e-3 * glm::length(s.dPdx));
    }
}

TEST(NoiseMaterials, ParallelOrBackwardDifferentialGivesAnInfiniteFootprint) {
    const Scene scene = parse(planeScene(
        R"({"kind": "noise", "field": "fbm", "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]]})"));
    const Tracer tracer = tracerOk(scene);
    const glm::dvec3 down(0.1, -1, 0.2);
    // dx parallel to the plane y = 0, dy pointing away from it (meets it behind the camera).
    const RayDifferential differential{{1, 0, 0}, {0.1, 1, 0.2}};
    const Sample s = tracer.traceDirection(down, &differential);
    ASSERT_TRUE(s.hit);
    EXPECT_TRUE(std::isinf(s.dPdx.x));
    EXPECT_TRUE(std::isinf(s.dPdy.x));
    // Every octave fades out: fbm = 0, the mid colour.
    expectNear(s.albedo, 0.5 * (kC0 + kC1), 1e-15);
}

TEST(NoiseMaterials, FarAwayPlaneFadesTheOctaves) {
    // 4 x 4 pixels over the same view: a pixel is 2 * 5 * tan(30 deg) / 4 / 4 = 0.36 object
    // units, footprint 4 * 0.36 > 0.5, so no octave is representable: fbm = 0 (mid colour) and
    // turbulence = its mean sum_o gain^o mean|n|.
    const std::string colors = R"("colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]])";
    const Scene fbmScene =
        parse(planeScene(R"({"kind": "noise", "field": "fbm", )" + colors + "}"));
    const Scene turbScene = parse(planeScene(
        R"({"kind": "noise", "field": "turbulence", "octaves": 3, "gain": 0.4, )" + colors + "}"));
    const Tracer fbmTracer = tracerOk(fbmScene), turbTracer = tracerOk(turbScene);
    const double mean = kTurbulenceMeanHermite * (1.0 + 0.4 + 0.16);
    for (auto [px, py] :
         std::vector<std::pair<double, double>>{{0.5, 0.5}, {2.5, 1.5}, {3.9, 3.1}}) {
        expectNear(fbmTracer.trace(px, py, 4, 4).albedo, 0.5 * (kC0 + kC1), 1e-15);
        expectNear(turbTracer.trace(px, py, 4, 4).albedo, mixColor(kC0, kC1, mean), 1e-12);
    }
    // Close up (1001 pixels: footprint 4 * 0.0014) the octaves are there: the hand formula with
    // that footprint, and not the mid colour.
    const double size = 2.0 * 5.0 * std::tan(std::numbers::pi / 6.0) / 1001.0 / 4.0;
    const MaterialDesc& m = fbmScene.materials[0];
    int away = 0;
    for (auto [px, py] : std::vector<std::pair<double, double>>{{100.5, 700.5}, {512, 333}}) {
        const Sample s = fbmTracer.trace(px, py, 1001, 1001);
        const double value = fbm(tables0(), 4.0 * s.objectPoint, noiseFractalParams(m), 4.0 * size);
        expectNear(s.albedo, mixColor(kC0, kC1, std::clamp(0.5 + 0.5 * value, 0.0, 1.0)), 1e-9);
        away += glm::length(s.albedo - 0.5 * (kC0 + kC1)) > 1e-3;
    }
    EXPECT_GT(away, 0);
}

// --- baked strategy ---------------------------------------------------------------------------

const char* kBakedCube = R"({"camera": {"position": [3, 2.5, 4], "target": [0, 0, 0], "fov": 45},
    "objects": [{"mesh": "cube", "transform": {"scale": [1, 0.5, 0.75]},
                 "material": {"kind": "noise", "strategy": "baked", "bakeResolution": 8,
                              "scale": 1.5, "offset": [300.25, -2, 1e6], "field": "fbm",
                              "colors": [[0.1, 0.2, 0.3], [0.9, 0.6, 0.4]]}}],
    "ambient": [1, 1, 1]})";

TEST(NoiseMaterialsBaked, GridHoldsTheFieldAtTexelCentres) {
    const Scene scene = parse(kBakedCube);
    const Tracer tracer = tracerOk(scene);
    const MaterialDesc& m = scene.materials[0];
    const MaterialInputs in = tracer.materialContext().inputs(0);
    ASSERT_NE(in.noise, nullptr);
    ASSERT_NE(in.baked, nullptr);
    const BakeDomain expected = noiseBakeDomain(scene, 0);
    const BakedField& g = *in.baked;
    EXPECT_EQ(g.domain.origin, expected.origin);
    EXPECT_EQ(g.domain.extent, expected.extent);
    ASSERT_EQ(g.domain.resolution, 8);
    ASSERT_EQ(g.values.size(), 512u);
    const double footprint = expected.texelFootprint();
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) {
                const glm::dvec3 centre =
                    expected.origin + (glm::dvec3(i, j, k) + 0.5) / 8.0 * expected.extent;
                const double value = noiseField(m, *in.noise, centre, footprint);
                EXPECT_EQ(g.texel(i, j, k), value);
                // The lookup at a centre is the texel itself (its weight is 1 to rounding).
                EXPECT_NEAR(g.sample(centre), value, 1e-12);
            }
}

TEST(NoiseMaterialsBaked, LookupIsTrilinearAndClampsAtTheEdges) {
    const Scene scene = parse(kBakedCube);
    const Tracer tracer = tracerOk(scene);
    const BakedField& g = *tracer.materialContext().inputs(0).baked;
    const BakeDomain& d = g.domain;
    auto at = [&](const glm::dvec3& texelCoordinate) {  // texel units: centre i at i + 0.5
        return d.origin + texelCoordinate / 8.0 * d.extent;
    };
    // Between the centres of texels (2..3, 4..5, 6..7) with weights (0.25, 0.5, 0.75).
    const glm::dvec3 a(0.25, 0.5, 0.75);
    double expected = 0.0;
    for (int dk = 0; dk < 2; ++dk)
        for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di)
                expected += (di ? a.x : 1 - a.x) * (dj ? a.y : 1 - a.y) * (dk ? a.z : 1 - a.z) *
                            g.texel(2 + di, 4 + dj, 6 + dk);
    EXPECT_NEAR(g.sample(at(glm::dvec3(2.5, 4.5, 6.5) + a)), expected, 1e-12);
    // Clamp to edge: at the box's corner (x = -0.5) and beyond it only the edge texels count.
    EXPECT_NEAR(g.sample(d.origin), g.texel(0, 0, 0), 1e-15);
    EXPECT_NEAR(g.sample(d.origin - d.extent), g.texel(0, 0, 0), 1e-15);
    EXPECT_NEAR(g.sample(d.origin + 2.0 * d.extent), g.texel(7, 7, 7), 1e-15);
    // Outside in x only: the bilinear blend in y, z of the face i = 0.
    const double face = 0.5 * (0.5 * (g.texel(0, 3, 1) + g.texel(0, 4, 1)) +
                               0.5 * (g.texel(0, 3, 2) + g.texel(0, 4, 2)));
    EXPECT_NEAR(g.sample(at({-3.0, 4.0, 2.0})), face, 1e-12);
    // The last half texel (x = N - 0.5 .. N) blends texel N-1 with its clamped copy.
    EXPECT_NEAR(g.sample(at({7.9, 0.5, 0.5})), g.texel(7, 0, 0), 1e-12);
    EXPECT_EQ(g.texel(-5, 9, 3), g.texel(0, 7, 3));
}

TEST(NoiseMaterialsBaked, ColourUsesTheLookupAtTheReducedOffset) {
    const Scene scene = parse(kBakedCube);
    const Tracer tracer = tracerOk(scene);
    const BakedField& g = *tracer.materialContext().inputs(0).baked;
    int hits = 0;
    for (int y = 1; y < 48; y += 3)
        for (int x = 1; x < 64; x += 3) {
            const Sample s = tracer.trace(x + 0.5, y + 0.5, 64, 48);
            if (!s.hit) continue;
            ++hits;
            const glm::dvec3 q = 1.5 * s.objectPoint + reduceNoiseOffset({300.25, -2, 1e6});
            const double t = std::clamp(0.5 + 0.5 * g.sample(q), 0.0, 1.0);
            expectNear(s.albedo, mixColor(kC0, kC1, t), 1e-12);
        }
    EXPECT_GT(hits, 20);
    // rebase false: the bake and the lookup both use the offset as given.
    Scene naive = scene;
    naive.materials[0].options["rebase"] = "false";
    const Tracer naiveTracer = tracerOk(naive);
    const BakedField& ng = *naiveTracer.materialContext().inputs(0).baked;
    EXPECT_EQ(ng.domain.origin.z, -1.5 + 1e6);
    const Sample s = naiveTracer.trace(32.5, 24.5, 64, 48);
    ASSERT_TRUE(s.hit);
    const double t = 0.5 + 0.5 * ng.sample(1.5 * s.objectPoint + glm::dvec3(300.25, -2, 1e6));
    expectNear(s.albedo, mixColor(kC0, kC1, std::clamp(t, 0.0, 1.0)), 1e-12);
}

// --- scenes -------------------------------------------------------------------------------------

const char* kNoiseScene = R"({"camera": {"position": [0.5, 2.5, 4], "target": [0, 0, 0], "fov": 50},
    "noise": {"seed": 7},
    "objects": [
        {"mesh": "plane", "transform": {"translate": [0, -1, 0], "scale": 3},
         "material": {"kind": "wood", "frequency": 6, "amplitude": 0.5}},
        {"mesh": {"type": "sphere", "rings": 16, "segments": 32},
         "transform": {"translate": [-1, 0, 0], "scale": 0.6},
         "material": {"kind": "marble", "colors": [[1, 1, 1], [0.2, 0.2, 0.3], [0.5, 0.1, 0.1]]}},
        {"mesh": "cube", "transform": {"translate": [1, 0, 0], "scale": 0.5},
         "material": {"kind": "mottled", "strategy": "baked", "bakeResolution": 16,
                      "softness": 0}},
        {"mesh": "cube", "transform": {"translate": [0, 0.2, -1.5], "scale": 0.4},
         "material": {"kind": "noise", "field": "turbulence", "weight": "quintic",
                      "offset": [1e6, 0, 0]}}],
    "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
    "ambient": [0.2, 0.2, 0.2], "environment": {"color": [0.1, 0.1, 0.2]}})";

TEST(NoiseMaterialsScene, ParsesAndRendersTheSameForAnyThreadCount) {
    const Scene scene = parse(kNoiseScene);
    ASSERT_EQ(scene.noiseSeed, 7u);
    const Tracer tracer = tracerOk(scene);
    ASSERT_NE(tracer.materialContext().noise, nullptr);
    EXPECT_EQ(tracer.materialContext().noise->seed, 7u);
    EXPECT_EQ(tracer.materialContext().noise->permutation, makeNoiseTables(7).permutation);
    EXPECT_NE(tracer.materialContext().inputs(2).baked, nullptr);
    EXPECT_EQ(tracer.materialContext().inputs(0).baked, nullptr);

    const Options base{.width = 48, .height = 32, .samplesPerAxis = 2, .threads = 1};
    Result<Frame> one = render(scene, base);
    ASSERT_TRUE(one.ok()) << one.error().message;
    for (const glm::vec4& c : one->rgba)
        for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(c[i]));
    for (int threads : {3, 8}) {
        Options options = base;
        options.threads = threads;
        Result<Frame> many = render(scene, options);
        ASSERT_TRUE(many.ok());
        EXPECT_EQ(
            std::memcmp(many->rgba.data(), one->rgba.data(), one->rgba.size() * sizeof(glm::vec4)),
            0);
        EXPECT_EQ(many->region, one->region);
        EXPECT_EQ(many->lower, one->lower);
        EXPECT_EQ(many->upper, one->upper);
    }
    // Wood rings and the hard mottled step are discontinuities: several regions per object, and
    // bounds that contain the value.
    std::set<uint32_t> ids(one->region.begin(), one->region.end());
    EXPECT_GT(ids.size(), 8u);
    ASSERT_TRUE(one->hasBounds());
    for (size_t i = 0; i < one->rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            EXPECT_LE(one->lower[i][c], one->rgba[i][c]);
            EXPECT_GE(one->upper[i][c], one->rgba[i][c]);
        }
    // The pixel is the mean of its samples traced with the k = 2 footprint.
    for (auto [x, y] : std::vector<std::pair<int, int>>{{10, 20}, {24, 16}, {40, 8}}) {
        glm::dvec3 sum(0.0);
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
                sum += tracer.trace(x + (i + 0.5) / 2, y + (j + 0.5) / 2, 48, 32, 2).color;
        const glm::dvec3 mean = sum / 4.0;
        for (int c = 0; c < 3; ++c)  // the frame's float storage of the mean
            EXPECT_EQ(one->at(x, y)[c], float(mean[c])) << x << "," << y << " channel " << c;
    }
}

TEST(NoiseMaterialsScene, TablesAreBuiltOnlyWhenNeeded) {
    const Scene scene = parse(planeScene(R"({"kind": "tiles", "size": 1,
        "colors": [[1, 1, 1], [0, 0, 0]]})"));
    const Tracer tracer = tracerOk(scene);
    EXPECT_EQ(tracer.materialContext().noise, nullptr);
    EXPECT_EQ(tracer.materialContext().inputs(0).baked, nullptr);
}

TEST(NoiseMaterialsScene, InvalidOptionsAreErrors) {
    // The loader rejects unknown values and keys.
    for (const char* bad :
         {R"({"kind": "noise", "strategy": "sparse"})", R"({"kind": "noise", "field": "curl"})",
          R"({"kind": "marble", "field": "fbm"})", R"({"kind": "wood", "weight": "cubic"})",
          R"({"kind": "mottled", "softness": -1})"}) {
        EXPECT_FALSE(parseScene(planeScene(bad), "bad.json").ok()) << bad;
    }
    // The reference rejects hand-built materials it cannot evaluate.
    Scene scene = parse(planeScene(R"({"kind": "marble"})"));
    ASSERT_TRUE(render(scene, {.width = 4, .height = 4}).ok());
    for (auto [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"weight", "cubic"}, {"strategy", "sparse"}, {"field", "curl"}, {"rebase", "maybe"}}) {
        Scene bad = scene;
        bad.materials[0].options[key] = value;
        Result<Frame> frame = render(bad, {.width = 4, .height = 4});
        ASSERT_FALSE(frame.ok()) << key;
        EXPECT_NE(frame.error().message.find(key), std::string::npos) << frame.error().message;
    }
    Scene missing = scene;
    missing.materials[0].scalars.erase("gain");
    EXPECT_FALSE(render(missing, {.width = 4, .height = 4}).ok());
    Scene colours = scene;
    colours.materials[0].scalars["colorCount"] = 4;
    EXPECT_FALSE(render(colours, {.width = 4, .height = 4}).ok());
    Scene octaves = scene;
    octaves.materials[0].scalars["octaves"] = 0;
    EXPECT_FALSE(render(octaves, {.width = 4, .height = 4}).ok());
    // Without tables the evaluation is NaN (render always provides them).
    const MaterialDesc& m = scene.materials[0];
    EXPECT_TRUE(std::isnan(materialAlbedo(m, glm::dvec3(0.1, 0.2, 0.3)).x));
}

}  // namespace
}  // namespace texmap::reference
