// The reference's environment mapping (environment_cube.h) and its cube sampler (sampler.h)
// against the Vulkan spec's table ("Cube Map Face Selection and Transformations"), written out
// again here: for each major axis, the face and the (s_c, t_c, r_c) it takes. Tolerances: 0
// where the arithmetic is exact in double (dyadic values), else 1e-12.
#include "environment_cube.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/environment_faces.h"
#include "reference.h"

namespace texmap::reference {
namespace {

// The spec's table, one row per layer: s_c, t_c as (component, sign), r_c's component.
struct TableRow {
    int sAxis;
    double sSign;
    int tAxis;
    double tSign;
    int major;
};
constexpr TableRow kSpecTable[6] = {
    {2, -1, 1, -1, 0},  // +X: sc = -rz, tc = -ry, rc = rx
    {2, +1, 1, -1, 0},  // -X: sc = +rz, tc = -ry
    {0, +1, 2, +1, 1},  // +Y: sc = +rx, tc = +rz
    {0, +1, 2, -1, 1},  // -Y: sc = +rx, tc = -rz
    {0, +1, 1, -1, 2},  // +Z: sc = +rx, tc = -ry
    {0, -1, 1, -1, 2},  // -Z: sc = -rx, tc = -ry
};

CubeFaceCoord fromTable(int face, glm::dvec3 d) {
    const TableRow& row = kSpecTable[face];
    const double rc = std::abs(d[row.major]);
    return {face, 0.5 * row.sSign * d[row.sAxis] / rc + 0.5,
            0.5 * row.tSign * d[row.tAxis] / rc + 0.5};
}

Texture faceColouredCube(int size) {
    TextureLevel level;
    level.width = level.height = size;
    level.depth = 6;
    level.texels.assign(size_t(size) * size * 6, glm::dvec4(0.0));
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) level.at(i, j, f) = glm::dvec4(10.0 * f, 0.0, 0.0, 1.0);
    Texture t;
    t.kind = Texture::Kind::Cube;
    t.levels.push_back(std::move(level));
    return t;
}

// cubeFace (the sampler's selection) agrees with the spec's table on random directions, and
// cubeFaceDirection (the build's inverse) lands on the face and coordinates it was asked for.
TEST(EnvironmentCube, FaceTableMatchesTheSpec) {
    uint64_t state = 12345;
    auto uniform = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
    };
    for (int n = 0; n < 2000; ++n) {
        const glm::dvec3 d(uniform(), uniform(), uniform());
        const glm::dvec3 a = glm::abs(d);
        // The major axis (no ties among random values).
        const int axis = a.x > a.y && a.x > a.z ? 0 : (a.y > a.z ? 1 : 2);
        const int face = 2 * axis + (d[axis] < 0.0 ? 1 : 0);
        const CubeFaceCoord got = cubeFace(d), want = fromTable(face, d);
        ASSERT_EQ(got.face, face);
        EXPECT_NEAR(got.s, want.s, 1e-12);
        EXPECT_NEAR(got.t, want.t, 1e-12);
    }
    for (int face = 0; face < 6; ++face)
        for (double s : {0.125, 0.5, 0.875})
            for (double t : {0.0625, 0.5, 0.9375}) {
                const glm::dvec3 d = cubeFaceDirection(face, s, t);
                EXPECT_EQ(std::abs(d[kSpecTable[face].major]), 1.0);
                const CubeFaceCoord c = fromTable(face, d);
                EXPECT_EQ(cubeFace(d).face, face) << face << " " << s << " " << t;
                EXPECT_EQ(c.s, s);
                EXPECT_EQ(c.t, t);
            }
}

// Ties: the spec recommends z over y over x (ties among major axes are left to the
// implementation, with that rule recommended; lavapipe follows it).
TEST(EnvironmentCube, TiedDirectionsPickTheSpecsFace) {
    const Texture cube = faceColouredCube(4);
    SamplerState nearest = cubeSampler();
    nearest.magFilter = nearest.minFilter = Filter::Nearest;
    const std::pair<glm::dvec3, int> cases[] = {
        {{1, 1, 1}, 4}, {{1, 1, 0}, 2}, {{0, 1, 1}, 4}, {{-1, -1, -1}, 5}};
    for (auto [dir, face] : cases) {
        EXPECT_EQ(cubeFace(dir).face, face);
        EXPECT_EQ(sampleLod(cube, nearest, dir, 0.0).x, 10.0 * face);
    }
}

// Half a texel from the edge between +Z and +X (linear): a value between the two faces' colours,
// here exactly their mean (the edge tap reads the adjacent face).
TEST(EnvironmentCube, HalfATexelFromAnEdgeBlendsTheTwoFaces) {
    const int n = 8;
    const Texture cube = faceColouredCube(n);
    // +Z at s = 1 - 0.5 / n: u = n - 0.5, i0 = n - 1 (alpha 0) ... the texel centre; at s = 1:
    // u = n, alpha 0.5 between +Z(n - 1) and +X(0).
    const glm::dvec3 atEdge = cubeFaceDirection(4, 1.0, 0.5 + 0.5 / n);
    EXPECT_EQ(sampleLod(cube, cubeSampler(), atEdge, 0.0).x, 0.5 * (40.0 + 0.0));
    const glm::dvec3 quarter = cubeFaceDirection(4, 1.0 - 0.25 / n, 0.5 + 0.5 / n);
    const double v = sampleLod(cube, cubeSampler(), quarter, 0.0).x;
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, 40.0);
    EXPECT_NEAR(v, 0.75 * 40.0, 1e-12);
}

// The reflected direction: unit, never below the surface, and the mirror rule's plain case.
TEST(EnvironmentCube, ReflectionBelowTheSurfaceIsMirroredAbove) {
    const glm::dvec3 g(0, 1, 0);
    // Head-on: R = v.
    const glm::dvec3 v = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
    const glm::dvec3 r = reflectionDirection(v, g, g);
    EXPECT_NEAR(glm::dot(r, g), glm::dot(v, g), 1e-12);
    EXPECT_NEAR(r.x, -v.x, 1e-12);
    // A grazing view with a normal tilted away from the eye: R points below; mirrored above.
    const glm::dvec3 grazing = glm::normalize(glm::dvec3(1.0, 0.02, 0.0));
    const glm::dvec3 tilted = glm::normalize(glm::dvec3(-0.3, 1.0, 0.0));
    const glm::dvec3 raw = 2.0 * glm::dot(tilted, grazing) * tilted - grazing;
    ASSERT_LT(glm::dot(raw, g), 0.0);
    const glm::dvec3 fixed = reflectionDirection(grazing, tilted, g);
    EXPECT_NEAR(glm::dot(fixed, g), -glm::dot(raw, g), 1e-12);
    EXPECT_NEAR(glm::length(fixed), 1.0, 1e-12);
    // Exactly tangent: finite.
    const glm::dvec3 tangent = reflectionDirection(glm::dvec3(1, 0, 0), g, g);
    EXPECT_TRUE(std::isfinite(tangent.x) && std::isfinite(tangent.y) && std::isfinite(tangent.z));
}

Frame panorama(int w, int h) {
    Frame f(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            f.at(x, y) =
                glm::vec4(float(x) / w, float(y) / h, 0.25f + 0.5f * float((x + y) % 2), 1);
    return f;
}

// A constant panorama gives a constant cube in every level; texels look up the panorama along
// their centres' directions; the bounds hold the cube's values, level by level.
TEST(EnvironmentCube, CubeFromPanoramaAndItsBounds) {
    Frame flat(16, 8);
    for (auto& c : flat.rgba) c = glm::vec4(0.5f, 0.25f, 2.0f, 1.0f);
    const Texture constant = cubeFromPanorama(flat, 8, 2);
    ASSERT_EQ(constant.levels.size(), 4u);
    for (const TextureLevel& level : constant.levels)
        for (const glm::dvec4& t : level.texels) EXPECT_EQ(t, glm::dvec4(0.5, 0.25, 2.0, 1.0));

    const Frame p = panorama(32, 16);
    const Texture cube = cubeFromPanorama(p, 8, 2);
    const glm::dvec2 uv = latLongCoordinates(cubeTexelDirection(3, 5, 2, 8));
    EXPECT_EQ(glm::dvec3(cube.levels[0].at(5, 2, 3)), sampleLatLong(p, uv.x, uv.y));
    LookupPrecision precision;
    precision.colorThreshold = glm::dvec4(0.0);
    precision.absoluteCoordError = std::ldexp(1.0, -11);
    const CubeBounds bounds = cubeBoundsFromPanorama(p, 8, precision, 2);
    for (size_t l = 0; l < cube.levels.size(); ++l)
        for (size_t i = 0; i < cube.levels[l].texels.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                EXPECT_LE(bounds.low.levels[l].texels[i][c], cube.levels[l].texels[i][c] + 1e-12);
                EXPECT_GE(bounds.high.levels[l].texels[i][c], cube.levels[l].texels[i][c] - 1e-12);
            }
}

}  // namespace
}  // namespace texmap::reference

namespace texmap::reference {
namespace {

// Source "surroundings": texel (i, j) of face f is what the centre sees along the direction the
// spec's table gives that texel (cubeTexelDirection), which checks the faces' cameras and the
// mirroring of their images (core/environment_faces.h) against the table.
TEST(EnvironmentCube, SurroundingsTexelsLookAlongTheirDirections) {
    const char* json = R"({
      "camera": {"position": [0, 0, 5]},
      "objects": [
        {"name": "mirror", "mesh": "sphere", "transform": {"scale": 0.5},
         "material": {"kind": "tiles", "size": 9, "colors": [[1,1,1],[1,1,1]], "reflectance": 1}},
        {"mesh": {"type": "sphere", "rings": 16, "segments": 32},
         "transform": {"translate": [3, 0.5, -1], "scale": 2.5},
         "material": {"kind": "stripes", "axis": [0.3, 1, 0.2], "width": 0.7,
                      "colors": [[0.9, 0.1, 0.1], [0.1, 0.2, 0.9]]}},
        {"mesh": "plane", "transform": {"translate": [0, -1, 0], "scale": 6},
         "material": {"kind": "stripes", "axis": "z", "width": 1.3,
                      "colors": [[0.2, 0.8, 0.2], [0.9, 0.9, 0.2]]}}],
      "ambient": [1, 1, 1],
      "environment": {"color": [0.3, 0.4, 0.5], "cube": {"size": 8, "source": "surroundings"}}
    })";
    auto scene = parseScene(json, "surroundings.json");
    ASSERT_TRUE(scene) << scene.error().message;
    Options options;
    options.threads = 2;
    options.positionTolerance = 0.0;
    options.footprintBounds = false;
    auto cube = cubeFromSurroundings(*scene, options);
    ASSERT_TRUE(cube) << cube.error().message;
    auto faces = surroundingsScene(*scene, 0);
    ASSERT_TRUE(faces) << faces.error().message;
    EXPECT_EQ(faces->objects.size(), 2u) << "the mirror is left out";
    auto tracer = Tracer::create(*faces);
    ASSERT_TRUE(tracer) << tracer.error().message;
    size_t hits = 0;
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) {
                const Sample s = tracer->traceDirection(cubeTexelDirection(face, i, j, 8));
                hits += s.hit ? 1 : 0;
                const glm::dvec4 t = cube->value.levels[0].at(i, j, face);
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(t[c], s.color[c], 1e-5) << face << " " << i << " " << j;
            }
    EXPECT_GT(hits, 40u) << "the faces see the objects";
}

}  // namespace
}  // namespace texmap::reference
