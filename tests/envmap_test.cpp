// Environment mapping with cube maps (issue 10): the GPU's cube lookups against the spec's face
// selection and seamless edge filtering (a compute probe, engine/gpu/cube_probe.h), the cube made
// from the panorama against the CPU reference's bounds in every level (a panorama with one Inf
// and one NaN texel, sanitised at load), the envmap scene against the reference, and grazing
// views without NaN. Sabotages of the reflection are in sabotage_test.cpp.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/compare.h"
#include "core/texture_frame.h"
#include "gpu/cube_probe.h"
#include "gpu/panorama_cube.h"
#include "gpu_fixture.h"
#include "reference/environment_cube.h"
#include "reference/lookup_verifier.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

using test::countNan;
using test::scenePath;

// Face f coloured (10 f, 0, 0); the GPU's cube and the reference's.
std::vector<glm::vec4> faceColours(uint32_t size) {
    std::vector<glm::vec4> texels(size_t(size) * size * 6);
    for (size_t i = 0; i < texels.size(); ++i)
        texels[i] = glm::vec4(10.0f * float(i / (size_t(size) * size)), 0.0f, 0.0f, 1.0f);
    return texels;
}
reference::Texture referenceCube(uint32_t size, const std::vector<glm::vec4>& texels) {
    reference::TextureLevel level;
    level.width = level.height = int(size);
    level.depth = 6;
    for (const glm::vec4& t : texels) level.texels.push_back(glm::dvec4(t));
    reference::Texture cube;
    cube.kind = reference::Texture::Kind::Cube;
    cube.levels.push_back(std::move(level));
    return cube;
}

class EnvmapGpu : public test::GpuTest {};

// (1,1,1), (1,1,0), (0,1,1), (-1,-1,-1) with a nearest sampler: the face the spec's rule picks
// (ties: z over y over x; the CPU reference follows the same rule, environment_cube_test.cpp).
TEST_F(EnvmapGpu, TiedDirectionsPickTheSpecsFace) {
    auto probe = CubeProbe::create(ctx(), compiler());
    ASSERT_TRUE(probe) << probe.error().message;
    ASSERT_TRUE((*probe)->setCube(4, faceColours(4)));
    const std::vector<std::pair<glm::vec3, int>> cases = {
        {{1, 1, 1}, 4}, {{1, 1, 0}, 2}, {{0, 1, 1}, 4}, {{-1, -1, -1}, 5}};
    std::vector<glm::vec4> lookups;
    for (const auto& c : cases) lookups.push_back(glm::vec4(c.first, 0.0f));
    auto results = (*probe)->run(VK_FILTER_NEAREST, lookups);
    ASSERT_TRUE(results) << results.error().message;
    for (size_t i = 0; i < cases.size(); ++i) {
        EXPECT_EQ((*results)[i].x, 10.0f * float(cases[i].second))
            << "direction " << cases[i].first.x << "," << cases[i].first.y << ","
            << cases[i].first.z;
        EXPECT_EQ(reference::cubeFace(glm::dvec3(cases[i].first)).face, cases[i].second);
    }
}

// Linear lookups half a texel, a quarter and none from an edge of each face: a value between the
// two faces' colours, and legal under the lookup verifier (the device's sub-texel precision,
// the CTS's 10 coordinate bits for cubes).
TEST_F(EnvmapGpu, LookupsNearAnEdgeBlendTheTwoFaces) {
    const uint32_t n = 8;
    auto probe = CubeProbe::create(ctx(), compiler());
    ASSERT_TRUE(probe) << probe.error().message;
    const std::vector<glm::vec4> texels = faceColours(n);
    ASSERT_TRUE((*probe)->setCube(n, texels));
    const reference::Texture cube = referenceCube(n, texels);
    std::vector<glm::vec4> lookups;
    std::vector<std::pair<int, int>> faces;
    for (int face = 0; face < 6; ++face)
        for (double offset : {0.5, 0.25, 0.0})  // texels from the edge s = 1
            for (double t : {0.3, 0.5, 0.7}) {
                const double s = 1.0 - offset / n;
                const glm::dvec3 d = reference::cubeFaceDirection(face, s, t);
                const glm::dvec3 beyond = reference::cubeFaceDirection(face, 1.0 + 0.5 / n, t);
                lookups.push_back(glm::vec4(glm::vec3(d), 0.0f));
                faces.push_back({face, reference::cubeFace(beyond).face});
            }
    auto results = (*probe)->run(VK_FILTER_LINEAR, lookups);
    ASSERT_TRUE(results) << results.error().message;
    reference::LookupPrecision precision;
    precision.subTexelBits = int(ctx().limits().subTexelPrecisionBits);
    precision.mipmapBits = int(ctx().limits().mipmapPrecisionBits);
    precision.coordBits = 10;
    precision.colorThreshold = glm::dvec4(1e-4);
    for (size_t i = 0; i < lookups.size(); ++i) {
        const double a = 10.0 * faces[i].first, b = 10.0 * faces[i].second;
        ASSERT_NE(faces[i].first, faces[i].second);
        const float v = (*results)[i].x;
        EXPECT_GE(v, std::min(a, b) - 1e-4) << i;
        EXPECT_LE(v, std::max(a, b) + 1e-4) << i;
        // Half a texel in: the last texel's centre (the face's own colour); nearer the edge the
        // adjacent face's texel takes part (seamless filtering).
        if (i % 9 >= 3)
            EXPECT_GT(std::abs(v - a), 1.0) << "the adjacent face is not read at lookup " << i;
        const auto verdict =
            reference::verifyLookup(cube, reference::cubeSampler(), glm::dvec3(lookups[i]),
                                    {0.0, 0.0}, glm::dvec4((*results)[i]), precision);
        EXPECT_TRUE(verdict.legal)
            << "lookup " << i << ": " << v << ", distance " << verdict.distance;
    }
}

// A 64x32 float panorama with one +Inf and one NaN texel.
std::string writeHostilePanorama() {
    const int w = 64, h = 32;
    std::vector<float> texels(size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* t = &texels[(size_t(y) * w + x) * 4];
            t[0] = 0.2f + 0.6f * float(x) / w;
            t[1] = 0.1f + 0.8f * float(y) / h;
            t[2] = (x / 8 + y / 8) % 2 ? 3.0f : 0.05f;  // an HDR checker
            t[3] = 1.0f;
        }
    texels[(size_t(5) * w + 7) * 4 + 0] = std::numeric_limits<float>::infinity();
    texels[(size_t(20) * w + 40) * 4 + 1] = std::numeric_limits<float>::quiet_NaN();
    // One file per test: ctest runs the tests that write it as parallel processes.
    const std::string dir = test::testOutputDir("envmap");
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/hostile_panorama_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                             ".exr";
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
    EXPECT_TRUE(out->open(path, spec));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
    out->close();
    return path;
}

// The panorama's Inf and NaN are replaced at load (texture_image.h); the cube built on the GPU
// then holds no NaN in any level, and every texel of every level lies within the reference's
// bounds (the panorama lookup's legal range per texel, box-filtered level by level), up to float
// rounding (1e-5 relative: the GPU sums four float texels per level).
TEST_F(EnvmapGpu, CubeFromPanoramaIsWithinTheReferenceInEveryLevel) {
    auto image = loadTextureImage(writeHostilePanorama(), ColorRole::Color);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->sanitizedTexels, 2u);
    auto panorama = uploadPanorama(ctx(), *image);
    ASSERT_TRUE(panorama) << panorama.error().message;
    const uint32_t size = 16;
    auto cube = PanoramaCube::create(ctx(), size, "test cube");
    ASSERT_TRUE(cube) << cube.error().message;
    CubeBuildShaders shaders;
    auto convert = compiler().compile(cubeFromPanoramaSource());
    auto mip = compiler().compile(cubeMipSource());
    ASSERT_TRUE(convert && mip);
    shaders.convert = convert->spirv;
    shaders.mip = mip->spirv;
    ASSERT_TRUE((*cube)->buildPipelines(ctx(), (*panorama)->setDesc, shaders));
    ASSERT_TRUE(buildCube(ctx(), **cube, **panorama));

    const Frame frame = textureToLinearFrame(*image);
    reference::LookupPrecision precision;
    precision.subTexelBits = int(ctx().limits().subTexelPrecisionBits);
    precision.colorThreshold = glm::dvec4(0.0);
    precision.absoluteCoordError = std::ldexp(1.0, -11);  // atan/acos (README, Tolerances)
    const reference::CubeBounds bounds =
        reference::cubeBoundsFromPanorama(frame, int(size), precision);
    ASSERT_EQ((*cube)->levels(), 5u);
    for (uint32_t level = 0; level < (*cube)->levels(); ++level) {
        auto bytes = readImage(ctx(), (*cube)->image(), level);
        ASSERT_TRUE(bytes) << bytes.error().message;
        const uint32_t s = size >> level;
        std::vector<glm::vec4> texels(size_t(s) * s * 6);
        ASSERT_EQ(bytes->size(), texels.size() * sizeof(glm::vec4));
        std::memcpy(texels.data(), bytes->data(), bytes->size());
        EXPECT_EQ(countNan(texels), 0u) << "level " << level;
        size_t outside = 0;
        for (size_t i = 0; i < texels.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                const double lo = bounds.low.levels[level].texels[i][c];
                const double hi = bounds.high.levels[level].texels[i][c];
                const double slack = 1e-5 * std::max(1.0, std::abs(hi));
                outside += !(texels[i][c] >= lo - slack && texels[i][c] <= hi + slack) ? 1 : 0;
            }
        EXPECT_EQ(outside, 0u) << "level " << level << ": texel channels outside the bounds";
    }
}

void printStats(const char* what, const CompareStats& stats) {
    std::printf("%s\n%s\n", what, formatStats(stats, CompareOptions{}).c_str());
}

void expectMatch(const test::SceneComparison& result, const std::string& name) {
    if (result.stats.failing > 0) {
        auto dir = writeComparisonImages(test::testOutputDir("envmap/" + name), result.actual,
                                         result.expected, result.diff);
        ADD_FAILURE() << result.stats.failing << " pixels outside tolerance; images in "
                      << (dir ? *dir : "(could not write)");
    }
}

// envmap.json: a mirror sphere and a bumped glTF box reflecting the courtyard panorama's cube,
// the skybox from the same cube.
TEST_F(EnvmapGpu, EnvmapSceneMatchesReference) {
    auto scene = loadScene(scenePath("envmap.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    printStats("envmap.json 320x180", result->stats);
    expectMatch(*result, "envmap");
    EXPECT_EQ(countNan(result->actual.rgba), 0u);
}

// Grazing views: a bumped mirror plane seen almost edge-on, where reflect() about the bumped
// normal points below the surface for many pixels (mirrored above, core/surface_options.h), and
// the hostile panorama: zero NaN pixels, and the reference's picture.
TEST_F(EnvmapGpu, GrazingViewsHaveNoNanAndMatchReference) {
    const std::string panorama = writeHostilePanorama();
    const std::string json = R"({
      "camera": {"position": [0, 0.08, 4], "target": [0, 0, -2], "fov": 50},
      "objects": [{"mesh": {"type": "plane", "divisions": 4}, "transform": {"scale": 6},
                   "material": {"kind": "tiles", "size": 10, "colors": [[0.5,0.5,0.5],[0.5,0.5,0.5]],
                                "bump": {"source": "noise", "scale": 3, "strength": 0.6},
                                "reflectance": 1.0}},
                  {"mesh": "sphere", "transform": {"translate": [0, 0.6, -1], "scale": 0.5},
                   "material": {"kind": "tiles", "size": 10, "colors": [[0.5,0.5,0.5],[0.5,0.5,0.5]],
                                "reflectance": 0.8, "roughness": 0.5}}],
      "ambient": [0.2, 0.2, 0.2],
      "environment": {"image": ")" +
                             panorama + R"(", "cube": {"size": 32}}
    })";
    auto scene = parseScene(json, test::testOutputDir("envmap") + "/grazing.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 160, 90, 1);
    ASSERT_TRUE(result) << result.error().message;
    printStats("grazing mirror plane 160x90", result->stats);
    EXPECT_EQ(countNan(result->actual.rgba), 0u);
    expectMatch(*result, "grazing");
}

// Source "surroundings" (issue 10 (a)): the six faces rendered by the surface pipelines from the
// mirror's centre, the mirror left out; the reflections against the reference, which makes its
// cube with its own renderer and bounds each texel by the faces' lower/upper frames.
std::string surroundingsJson() {
    return R"({
      "camera": {"position": [0.5, 0.8, 4], "target": [0, 0, 0], "fov": 45},
      "objects": [
        {"name": "mirror", "mesh": {"type": "sphere", "rings": 64, "segments": 128},
         "material": {"kind": "tiles", "size": 9, "colors": [[0.8,0.8,0.8],[0.8,0.8,0.8]],
                      "reflectance": 0.85}},
        {"mesh": {"type": "sphere", "rings": 32, "segments": 64},
         "transform": {"translate": [2.2, 0.3, -1.5], "scale": 0.8},
         "material": {"kind": "stripes", "axis": [0.3, 1, 0.2], "width": 0.3,
                      "colors": [[0.9, 0.1, 0.1], [0.1, 0.2, 0.9]]}},
        {"mesh": "plane", "transform": {"translate": [0, -1, 0], "scale": 6},
         "material": {"kind": "stripes", "axis": "z", "width": 0.8,
                      "colors": [[0.2, 0.7, 0.2], [0.9, 0.9, 0.2]]}}],
      "lights": [{"type": "directional", "direction": [-0.4, -1.0, -0.6], "intensity": 1.0}],
      "ambient": [0.3, 0.3, 0.3],
      "environment": {"color": [0.3, 0.4, 0.6], "cube": {"size": 64, "source": "surroundings",
                                                        "center": "mirror"}}
    })";
}

TEST_F(EnvmapGpu, SurroundingsCubeMatchesReference) {
    auto scene = parseScene(surroundingsJson(), "surroundings.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1);
    ASSERT_TRUE(result) << result.error().message;
    printStats("surroundings cube 320x180", result->stats);
    EXPECT_EQ(countNan(result->actual.rgba), 0u);
    expectMatch(*result, "surroundings");
}

// The faces copied without mirroring (the surroundings-unmirrored defect): the reflections show
// the surroundings mirrored, and the comparison fails inside the texture rule's pixels.
TEST_F(EnvmapGpu, UnmirroredSurroundingsFail) {
    auto scene = parseScene(surroundingsJson(), "surroundings.json");
    ASSERT_TRUE(scene) << scene.error().message;
    RendererOptions options;
    options.defects = {"surroundings-unmirrored"};
    auto result = test::compareWithReference(ctx(), compiler(), *scene, 320, 180, 1, options);
    ASSERT_TRUE(result) << result.error().message;
    std::printf("defect surroundings-unmirrored: %zu failing pixels, %zu in texture\n",
                result->stats.failing, result->stats.ruleFailing[2]);
    // About half of what was measured when written (1726 failing, 1623 in texture).
    EXPECT_GE(result->stats.failing, 850u) << "the defect went unnoticed";
    EXPECT_GE(result->stats.ruleFailing[2], 800u);
}

}  // namespace
}  // namespace texmap
