// Conventions pinned by known answers (issue 20, part 5; docs/conventions.md): what a frame must
// show is worked out here from the specs and the lecture's formulas, without the code under test,
// and both renderers (the GPU and the CPU reference) are held to it. A convention error made on
// both sides passes every GPU-vs-reference comparison by construction; each sabotage below is
// such an error, applied to both renderers at once through the scene they share, and must fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu/render_path.h"
#include "gpu/renderer.h"
#include "gpu_fixture.h"
#include "reference/reference.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

constexpr double kPi = std::numbers::pi;

// --- the globe: north, east and Greenwich ---------------------------------------------------
//
// The ramp texture (tools/make_ramp_texture.py): texel (i, j) of 256 x 128 holds (i, 2j, 0)/255,
// so an unlit frame with nearest filtering and the linear colour space decodes to the texel
// looked up. The globe as globe.json draws it (a unit UV sphere, the spherical mapping,
// uvOffset [0.5, 0]), turned by rotate [-90, 0, 0] (object z, the lecture's pole, to world +y).
// The known answer, from an equirectangular map's definition (column = longitude from -180 deg
// at the left edge, row = latitude from +90 deg at the top) and the globe's intent (north up,
// Greenwich at object x, which rotate [-90, 0, 0] leaves at world +x, east = north x Greenwich):
// at the camera ray's hit q on the exact unit sphere (computed here),
//   lat = asin(q.y), lon = atan2(q . east, q . greenwich), east = (0, 1, 0) x (1, 0, 0) = -z,
//   i = floor(256 (lon + pi) / (2 pi)), j = floor(128 (pi / 2 - lat) / pi).
const int kRampWidth = 256, kRampHeight = 128;
const int kGlobeSize = 96;
const glm::dvec3 kGlobeCamera(2.5, 0.9, 2.5);  // sees longitudes about -135..45 deg: no seam

std::string globeScene(const std::string& rotate, const std::string& uvScale,
                       const std::string& uvOffset) {
    return R"({"camera": {"position": [2.5, 0.9, 2.5], "target": [0, 0, 0], "fov": 50},
      "materials": {"ramp": {"kind": "image", "file": "../textures/ramp_256x128.png",
        "colorspace": "linear", "mapping": "spherical", "uvScale": )" +
           uvScale + R"(, "uvOffset": )" + uvOffset +
           R"(, "filter": "nearest", "mipmaps": false, "wrap": ["repeat", "clamp"]}},
      "objects": [{"name": "globe", "mesh": {"type": "sphere", "rings": 96, "segments": 192},
                   "transform": {"rotate": )" +
           rotate + R"(}, "material": "ramp"}],
      "lights": [], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
}

// The camera ray through pixel centre (x + 0.5, y + 0.5) (row 0 at the top), a pinhole with the
// vertical field of view fov looking at the origin with up +y.
glm::dvec3 cameraRay(double px, double py, int size, double fovDegrees, const glm::dvec3& eye) {
    const glm::dvec3 forward = glm::normalize(-eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double t = std::tan(fovDegrees * kPi / 360.0);
    const double ndcX = 2.0 * px / size - 1.0, ndcY = 1.0 - 2.0 * py / size;
    return forward + ndcX * t * right + ndcY * t * up;
}

// The first hit on the unit sphere, and the cosine between the ray and the normal there.
std::optional<std::pair<glm::dvec3, double>> hitSphere(const glm::dvec3& o, const glm::dvec3& w) {
    const double ww = glm::dot(w, w);
    const double b = -glm::dot(o, w) / ww;
    const glm::dvec3 f = o + b * w;
    const double h = (1.0 - glm::dot(f, f)) / ww;
    if (h < 0.0) return std::nullopt;
    const glm::dvec3 q = o + (b - std::sqrt(h)) * w;
    return std::make_pair(q, -glm::dot(q, w) / std::sqrt(ww));
}

struct Texel {
    int i, j;
};

Texel expectedGlobeTexel(const glm::dvec3& q) {
    const glm::dvec3 north(0, 1, 0), greenwich(1, 0, 0), east = glm::cross(north, greenwich);
    const double lat = std::asin(std::clamp(glm::dot(q, north), -1.0, 1.0));
    const double lon = std::atan2(glm::dot(q, east), glm::dot(q, greenwich));
    return {int(std::floor(kRampWidth * (lon + kPi) / (2.0 * kPi))),
            int(std::floor(kRampHeight * (kPi / 2.0 - lat) / kPi))};
}

Texel decodeRamp(const glm::vec4& c) {
    return {int(std::lround(255.0 * c.r)), int(std::lround(255.0 * c.g)) / 2};
}

struct KnownAnswer {
    size_t checked = 0, wrong = 0;
};

// Pixels whose ray meets the exact sphere at less than 60 degrees from the normal (nearer the limb
// the facets and the sphere see different points): the decoded texel within 1 of the known one
// on each axis (a texel boundary may fall either side: nearest filtering at the coordinate's
// precision, and the facet's direction against the sphere's hit, well under a texel of 256).
KnownAnswer checkGlobe(const Frame& frame) {
    KnownAnswer r;
    for (int y = 0; y < kGlobeSize; ++y)
        for (int x = 0; x < kGlobeSize; ++x) {
            const glm::dvec3 w = cameraRay(x + 0.5, y + 0.5, kGlobeSize, 50.0, kGlobeCamera);
            const auto hit = hitSphere(kGlobeCamera, w);
            if (!hit || hit->second < 0.5) continue;
            const Texel want = expectedGlobeTexel(hit->first);
            const Texel got = decodeRamp(frame.rgba[size_t(y) * kGlobeSize + x]);
            const int di = std::abs(got.i - want.i), dj = std::abs(got.j - want.j);
            ++r.checked;
            if (std::min(di, kRampWidth - di) > 1 || dj > 1) ++r.wrong;
        }
    return r;
}

struct GlobeCase {
    const char* name;
    const char* rotate;
    const char* uvScale;
    const char* uvOffset;
    bool sabotage;
};

void PrintTo(const GlobeCase& c, std::ostream* os) {
    *os << c.name;
}

class GlobeConventions : public test::GpuTest, public ::testing::WithParamInterface<GlobeCase> {};

// Both renderers against the known answer: 0 wrong pixels as the scene means it; under each
// sabotage (the scene's shared convention changed) most of the checked pixels wrong on both.
TEST_P(GlobeConventions, RampDecodesToTheLecturesFormulaOnTheExactSphere) {
    const GlobeCase& c = GetParam();
    auto scene = parseScene(globeScene(c.rotate, c.uvScale, c.uvOffset),
                            test::scenePath("conventions_globe.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    std::vector<std::pair<std::string, KnownAnswer>> results;
    for (RenderPath path : {RenderPath::Raster, RenderPath::Compute}) {
        RendererOptions options;
        options.path = path;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto gpu = captureFrame(**renderer, {kGlobeSize, kGlobeSize, 1});
        ASSERT_TRUE(gpu) << gpu.error().message;
        results.emplace_back(path == RenderPath::Raster ? "gpu raster" : "gpu compute",
                             checkGlobe(*gpu));
    }
    auto reference =
        reference::render(*scene, test::referenceOptions(ctx(), kGlobeSize, kGlobeSize, 1));
    ASSERT_TRUE(reference) << reference.error().message;
    results.emplace_back("reference", checkGlobe(*reference));
    for (const auto& [who, r] : results) {
        std::printf("globe %s, %s: %zu of %zu pixels wrong\n", c.name, who.c_str(), r.wrong,
                    r.checked);
        ASSERT_GT(r.checked, size_t(kGlobeSize * kGlobeSize / 8)) << who;
        if (!c.sabotage)
            EXPECT_EQ(r.wrong, 0u) << who;
        else
            EXPECT_GT(r.wrong, r.checked / 2) << who << " under the sabotage";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Ramp, GlobeConventions,
    ::testing::Values(GlobeCase{"as_meant", "[-90, 0, 0]", "[1, 1]", "[0.5, 0]", false},
                      // North: the pole axis turned to -y (the map upside down and mirrored).
                      GlobeCase{"north_flipped", "[90, 0, 0]", "[1, 1]", "[0.5, 0]", true},
                      // East: u mirrored (s = 0.5 - u: longitudes grow westward).
                      GlobeCase{"east_mirrored", "[-90, 0, 0]", "[-1, 1]", "[0.5, 0]", true},
                      // Greenwich: uvOffset 0.52 (Greenwich 7.2 degrees, five texels of 256, off).
                      GlobeCase{"greenwich_shifted", "[-90, 0, 0]", "[1, 1]", "[0.52, 0]", true}),
    [](const auto& info) { return std::string(info.param.name); });

// --- glTF's UV origin ------------------------------------------------------------------------
//
// glTF 2.0, "Texture coordinates": "the origin of the UV coordinates (0, 0) corresponds to the
// upper left corner of a texture image". The model (tools/make_uv_origin_model.py) is the quad
// [-1, 1]^2 at z = 0 with UV (0, 0) at its top-left corner, (1, 0) top-right, (0, 1) bottom-left,
// (1, 1) bottom-right, and a 2x2 base-colour image red, green (top row), blue, white (bottom row),
// NEAREST: seen from +z (up +y), the quad's top-left quarter is red, top-right green, bottom-left
// blue, bottom-right white. Unlit (ambient 1, no lights), the sRGB-decoded 0 and 255 are 0 and 1.
const int kQuadSize = 64;

const char* kUvOriginScene = R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov": 45},
  "objects": [{"name": "quad", "mesh": {"gltf": "../models/UvOrigin-glTF/UvOrigin.gltf"},
               "material": "model"}],
  "lights": [], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";

// The quad's corner (sx, sy) = (-1 or 1, -1 or 1) seen at pixel centres: a pinhole at z = 4 with a
// 45 degree vertical field of view puts world (x, y, 0) at pixel x_p = 32 (1 + x / (4 tan 22.5)),
// y_p = 32 (1 - y / (4 tan 22.5)); the pixels whose centres lie inside the quarter by at least one
// pixel.
struct Quarter {
    const char* name;
    double x0, x1, y0, y1;  // world
    glm::vec3 colour;
};
const Quarter kQuarters[] = {{"top-left", -1, 0, 0, 1, {1, 0, 0}},
                             {"top-right", 0, 1, 0, 1, {0, 1, 0}},
                             {"bottom-left", -1, 0, -1, 0, {0, 0, 1}},
                             {"bottom-right", 0, 1, -1, 0, {1, 1, 1}}};

// Wrong quarters: those whose pixels are not all their colour (within 1/255).
int wrongQuarters(const Frame& frame, std::string& what, const glm::vec3 (*expected)[4] = nullptr) {
    const double k = 4.0 * std::tan(22.5 * kPi / 180.0);
    const auto pixel = [&](double world, bool vertical) {
        return 0.5 * kQuadSize * (1.0 + (vertical ? -world : world) / k);
    };
    int wrong = 0;
    for (const Quarter& q : kQuarters) {
        size_t bad = 0, seen = 0;
        for (int y = 0; y < kQuadSize; ++y)
            for (int x = 0; x < kQuadSize; ++x) {
                const double cx = x + 0.5, cy = y + 0.5;
                if (cx < pixel(q.x0, false) + 1 || cx > pixel(q.x1, false) - 1 ||
                    cy < pixel(q.y1, true) + 1 || cy > pixel(q.y0, true) - 1)
                    continue;
                ++seen;
                const glm::vec4 c = frame.rgba[size_t(y) * kQuadSize + x];
                const glm::vec3 want = expected ? (*expected)[&q - kQuarters] : q.colour;
                if (glm::any(
                        glm::greaterThan(glm::abs(glm::vec3(c) - want), glm::vec3(1.0f / 255.0f))))
                    ++bad;
            }
        if (seen == 0 || bad > 0) {
            ++wrong;
            what += std::string(" ") + q.name + " (" + std::to_string(bad) + " of " +
                    std::to_string(seen) + ")";
        }
    }
    return wrong;
}

struct UvCase {
    const char* name;
    bool flipV, mirrorU;  // the sabotage: applied to the loaded mesh's UVs, so both renderers
};

void PrintTo(const UvCase& c, std::ostream* os) {
    *os << c.name;
}

class GltfUvOrigin : public test::GpuTest, public ::testing::WithParamInterface<UvCase> {};

TEST_P(GltfUvOrigin, TheQuadsCornersShowTheImagesCorners) {
    const UvCase& c = GetParam();
    auto scene = parseScene(kUvOriginScene, test::scenePath("conventions_uv_origin.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    // The sabotage, in the scene both renderers read: the OpenGL-style origin (v -> 1 - v) or a
    // mirrored u, as a loader with the wrong convention would make.
    for (SceneObject& o : scene->objects) {
        Mesh m = *o.mesh;
        for (glm::vec2& uv : m.uvs) {
            if (c.flipV) uv.y = 1.0f - uv.y;
            if (c.mirrorU) uv.x = 1.0f - uv.x;
        }
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    std::vector<std::pair<std::string, Frame>> frames;
    for (RenderPath path : {RenderPath::Raster, RenderPath::Compute}) {
        RendererOptions options;
        options.path = path;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto frame = captureFrame(**renderer, {kQuadSize, kQuadSize, 1});
        ASSERT_TRUE(frame) << frame.error().message;
        frames.emplace_back(path == RenderPath::Raster ? "gpu raster" : "gpu compute",
                            std::move(frame).value());
    }
    auto reference =
        reference::render(*scene, test::referenceOptions(ctx(), kQuadSize, kQuadSize, 1));
    ASSERT_TRUE(reference) << reference.error().message;
    frames.emplace_back("reference", std::move(reference).value());
    for (const auto& [who, frame] : frames) {
        std::string what;
        const int wrong = wrongQuarters(frame, what);
        std::printf("uv origin %s, %s: %d wrong quarters%s\n", c.name, who.c_str(), wrong,
                    what.c_str());
        if (!c.flipV && !c.mirrorU)
            EXPECT_EQ(wrong, 0) << who << ":" << what;
        else
            EXPECT_EQ(wrong, 4) << who << " under the sabotage:" << what;
    }
}

INSTANTIATE_TEST_SUITE_P(Quad, GltfUvOrigin,
                         ::testing::Values(UvCase{"as_specified", false, false},
                                           UvCase{"v_flipped", true, false},
                                           UvCase{"u_mirrored", false, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// --- glTF's wrap modes -----------------------------------------------------------------------
//
// glTF 2.0, samplers: wrapS/wrapT 10497 REPEAT, 33648 MIRRORED_REPEAT, 33071 CLAMP_TO_EDGE, the
// GL names of Vulkan's VK_SAMPLER_ADDRESS_MODE_REPEAT, _MIRRORED_REPEAT and _CLAMP_TO_EDGE
// (Vulkan, "Wrapping Operation"; for NEAREST the texel index i = floor(2 u) of the 2x2 image):
//   repeat: i mod 2;  mirrored repeat: (i mod 4) in 0, 1, 2, 3 -> 0, 1, 1, 0;  clamp: clamp(i, 0,
//   1).
// The models (tools/make_uv_origin_model.py) are the UV-origin quad with UVs from (-1, -1) at the
// top-left to (2, 2) at the bottom-right: 6 x 6 cells of one texel each, cell (a, b) (column a
// from the left, row b from the top) at u = -1 + (a + 0.5) / 2, v = -1 + (b + 0.5) / 2, so
// i = a - 2, j = b - 2; its centre is at world x = -1 + (a + 0.5) / 3, y = 1 - (b + 0.5) / 3.
int wrapIndex(int i, const std::string& mode) {
    if (mode == "repeat") return ((i % 2) + 2) % 2;
    if (mode == "mirror") {
        const int m = ((i % 4) + 4) % 4;
        return m == 0 || m == 3 ? 0 : 1;
    }
    return std::clamp(i, 0, 1);
}

// The 2x2 image: row 0 red, green; row 1 blue, white.
glm::vec3 cornerTexel(int i, int j) {
    const glm::vec3 texels[2][2] = {{{1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 1, 1}}};
    return texels[j][i];
}

const int kWrapSize = 96;

// Cells whose centre pixel and its 4 neighbours are not all the expected texel (within 1/255).
int wrongCells(const Frame& frame, const std::string& mode) {
    const double k = 4.0 * std::tan(22.5 * kPi / 180.0);
    int wrong = 0;
    for (int b = 0; b < 6; ++b)
        for (int a = 0; a < 6; ++a) {
            const double x = -1.0 + (a + 0.5) / 3.0, y = 1.0 - (b + 0.5) / 3.0;
            const int px = int(std::floor(0.5 * kWrapSize * (1.0 + x / k)));
            const int py = int(std::floor(0.5 * kWrapSize * (1.0 - y / k)));
            const glm::vec3 want = cornerTexel(wrapIndex(a - 2, mode), wrapIndex(b - 2, mode));
            bool ok = true;
            for (const glm::ivec2 d : {glm::ivec2(0, 0), glm::ivec2(1, 0), glm::ivec2(-1, 0),
                                       glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
                const glm::vec4 c = frame.rgba[size_t(py + d.y) * kWrapSize + size_t(px + d.x)];
                ok = ok && !glm::any(glm::greaterThan(glm::abs(glm::vec3(c) - want),
                                                      glm::vec3(1.0f / 255.0f)));
            }
            wrong += ok ? 0 : 1;
        }
    return wrong;
}

struct WrapCase {
    const char* name;
    const char* model;    // UvOrigin-glTF/<model>
    const char* mode;     // the spec's meaning of its wrapS/wrapT, as texmap names it
    const char* swapped;  // "": as loaded; else the sabotage: the desc's wrap set to this
};

void PrintTo(const WrapCase& c, std::ostream* os) {
    *os << c.name;
}

class GltfWrapModes : public test::GpuTest, public ::testing::WithParamInterface<WrapCase> {};

TEST_P(GltfWrapModes, CellsShowTheWrappedTexels) {
    const WrapCase& c = GetParam();
    const std::string json =
        std::string(R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov": 45},
      "objects": [{"name": "quad", "mesh": {"gltf": "../models/UvOrigin-glTF/)") +
        c.model + R"("}, "material": "model"}],
      "lights": [], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
    auto scene = parseScene(json, test::scenePath("conventions_wrap.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    // The sabotage, in the material both renderers read: the loader's mapping of the glTF
    // sampler confused (one mode for another).
    if (*c.swapped)
        for (MaterialDesc& m : scene->materials)
            if (m.kind == "gltf") m.options["wrapU"] = m.options["wrapV"] = c.swapped;
    std::vector<std::pair<std::string, Frame>> frames;
    for (RenderPath path : {RenderPath::Raster, RenderPath::Compute}) {
        RendererOptions options;
        options.path = path;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto frame = captureFrame(**renderer, {kWrapSize, kWrapSize, 1});
        ASSERT_TRUE(frame) << frame.error().message;
        frames.emplace_back(path == RenderPath::Raster ? "gpu raster" : "gpu compute",
                            std::move(frame).value());
    }
    auto reference =
        reference::render(*scene, test::referenceOptions(ctx(), kWrapSize, kWrapSize, 1));
    ASSERT_TRUE(reference) << reference.error().message;
    frames.emplace_back("reference", std::move(reference).value());
    for (const auto& [who, frame] : frames) {
        const int wrong = wrongCells(frame, c.mode);
        std::printf("wrap %s, %s: %d of 36 cells wrong\n", c.name, who.c_str(), wrong);
        if (!*c.swapped)
            EXPECT_EQ(wrong, 0) << who;
        else
            EXPECT_GE(wrong, 20) << who << " under the sabotage";
    }
}

// Under each swap at least 20 of the 36 cells differ, counted by hand over i = -2..3 per axis:
// repeat gives 0 1 0 1 0 1, mirrored repeat 1 0 0 1 1 0, clamp 0 0 0 1 1 1. Repeat and mirror
// agree on 2 of the 6 indices, so 36 - 2 * 2 = 32 cells differ; clamp and repeat on 4, so
// 36 - 4 * 4 = 20.
INSTANTIATE_TEST_SUITE_P(
    Quad, GltfWrapModes,
    ::testing::Values(WrapCase{"repeat", "WrapRepeat.gltf", "repeat", ""},
                      WrapCase{"mirrored_repeat", "WrapMirror.gltf", "mirror", ""},
                      WrapCase{"clamp_to_edge", "WrapClamp.gltf", "clamp", ""},
                      WrapCase{"repeat_read_as_mirror", "WrapRepeat.gltf", "repeat", "mirror"},
                      WrapCase{"mirror_read_as_repeat", "WrapMirror.gltf", "mirror", "repeat"},
                      WrapCase{"clamp_read_as_repeat", "WrapClamp.gltf", "clamp", "repeat"}),
    [](const auto& info) { return std::string(info.param.name); });

// --- KHR_texture_transform --------------------------------------------------------------------
//
// KHR_texture_transform (README, "Overview"): uvTransformed = (T * R * S) * (uv, 1), with T the
// offset's translation, R the rotation, S the scale: the scale first, the offset last.
// TextureTransform.gltf is the UV-origin quad with offset [0.5, 0] and scale [0.5, 1] (no
// rotation): u' = 0.5 u + 0.5, v' = v. The left quarters (u in [0, 0.5]) read u' in [0.5, 0.75]
// and the right ones [0.75, 1]: column 1 of the 2x2 image on both; rows as without the
// transform. So green top-left and top-right, white bottom-left and bottom-right.
// The sabotages remap the loaded (transformed) UVs w = M uv to what a wrong implementation makes
// of the file's uv = M^-1 w: the extension ignored (uv itself: red, green, blue, white), or the
// offset applied before the scale (S * T: u' = 0.5 (u + 0.5), the left quarters in column 0).
const glm::vec3 kTransformed[4] = {{0, 1, 0}, {0, 1, 0}, {1, 1, 1}, {1, 1, 1}};

struct TransformCase {
    const char* name;
    int sabotage;  // 0 none, 1 the extension ignored, 2 offset before scale
    int wrongQuarters;
};

void PrintTo(const TransformCase& c, std::ostream* os) {
    *os << c.name;
}

class GltfTextureTransform : public test::GpuTest,
                             public ::testing::WithParamInterface<TransformCase> {};

TEST_P(GltfTextureTransform, OffsetAfterScaleAsTheExtensionsMatrix) {
    const TransformCase& c = GetParam();
    const std::string json =
        R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov": 45},
      "objects": [{"name": "quad", "mesh": {"gltf": "../models/UvOrigin-glTF/TextureTransform.gltf"},
                   "material": "model"}],
      "lights": [], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
    auto scene = parseScene(json, test::scenePath("conventions_transform.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    for (SceneObject& o : scene->objects) {
        Mesh m = *o.mesh;
        for (glm::vec2& w : m.uvs) {
            const glm::vec2 uv((w.x - 0.5f) / 0.5f, w.y);  // the file's uv = M^-1 w
            if (c.sabotage == 1) w = uv;
            if (c.sabotage == 2) w = glm::vec2(0.5f * (uv.x + 0.5f), uv.y);
        }
        o.mesh = std::make_shared<const Mesh>(std::move(m));
    }
    std::vector<std::pair<std::string, Frame>> frames;
    for (RenderPath path : {RenderPath::Raster, RenderPath::Compute}) {
        RendererOptions options;
        options.path = path;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto frame = captureFrame(**renderer, {kQuadSize, kQuadSize, 1});
        ASSERT_TRUE(frame) << frame.error().message;
        frames.emplace_back(path == RenderPath::Raster ? "gpu raster" : "gpu compute",
                            std::move(frame).value());
    }
    auto reference =
        reference::render(*scene, test::referenceOptions(ctx(), kQuadSize, kQuadSize, 1));
    ASSERT_TRUE(reference) << reference.error().message;
    frames.emplace_back("reference", std::move(reference).value());
    for (const auto& [who, frame] : frames) {
        std::string what;
        const int wrong = wrongQuarters(frame, what, &kTransformed);
        std::printf("texture transform %s, %s: %d wrong quarters%s\n", c.name, who.c_str(), wrong,
                    what.c_str());
        EXPECT_EQ(wrong, c.wrongQuarters) << who << ":" << what;
    }
}

// Ignored: top-left red and bottom-left blue instead of green and white (2 quarters); offset
// before scale: the left quarters in column 0, red and blue (2 quarters).
INSTANTIATE_TEST_SUITE_P(Quad, GltfTextureTransform,
                         ::testing::Values(TransformCase{"as_specified", 0, 0},
                                           TransformCase{"ignored", 1, 2},
                                           TransformCase{"offset_before_scale", 2, 2}),
                         [](const auto& info) { return std::string(info.param.name); });

// KHR_texture_transform's rotation. The extension's GLSL listing (mat3(cos, sin, 0, -sin, cos,
// 0, ...), column-major: u' = cos u - sin v) is a counter-clockwise rotation with v up, which
// KhronosGroup/glTF issue #1563 ("KHR_texture_transform has the wrong rotation matrix") and the
// clarification of pull request #1624 correct: in glTF's UV space (v down) the rotation that the
// implementations and the sample model TextureTransformTest use is
//   u' = cos(r) u + sin(r) v,  v' = -sin(r) u + cos(r) v.
// TextureTransformRotate.gltf: rotation pi/2, offset [0, 1], so u' = v, v' = 1 - u: the
// top-left quarter (u, v near (0.25, 0.25)) reads (0.25, 0.75), blue; top-right red, bottom-left
// white, bottom-right green. The sabotage: the listing's matrix taken literally (the rotation
// reversed: u' = -v, v' = u + 1, clamped to column 0, row 1: blue everywhere), 3 quarters wrong.
const glm::vec3 kRotated[4] = {{0, 0, 1}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};

class GltfTextureRotation : public test::GpuTest, public ::testing::WithParamInterface<bool> {};

TEST_P(GltfTextureRotation, QuarterTurnAsTheImplementationsAndTheSampleModel) {
    const bool reversed = GetParam();
    const std::string json =
        R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov": 45},
      "objects": [{"name": "quad",
                   "mesh": {"gltf": "../models/UvOrigin-glTF/TextureTransformRotate.gltf"},
                   "material": "model"}],
      "lights": [], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
    auto scene = parseScene(json, test::scenePath("conventions_rotation.json"));
    ASSERT_TRUE(scene) << scene.error().message;
    if (reversed)
        for (SceneObject& o : scene->objects) {
            Mesh m = *o.mesh;
            for (glm::vec2& w : m.uvs) {
                const glm::vec2 uv(1.0f - w.y, w.x);  // the file's uv: w = (v, 1 - u)
                w = glm::vec2(-uv.y, uv.x + 1.0f);
            }
            o.mesh = std::make_shared<const Mesh>(std::move(m));
        }
    std::vector<std::pair<std::string, Frame>> frames;
    for (RenderPath path : {RenderPath::Raster, RenderPath::Compute}) {
        RendererOptions options;
        options.path = path;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        ASSERT_TRUE(renderer) << renderer.error().message;
        auto frame = captureFrame(**renderer, {kQuadSize, kQuadSize, 1});
        ASSERT_TRUE(frame) << frame.error().message;
        frames.emplace_back(path == RenderPath::Raster ? "gpu raster" : "gpu compute",
                            std::move(frame).value());
    }
    auto reference =
        reference::render(*scene, test::referenceOptions(ctx(), kQuadSize, kQuadSize, 1));
    ASSERT_TRUE(reference) << reference.error().message;
    frames.emplace_back("reference", std::move(reference).value());
    for (const auto& [who, frame] : frames) {
        std::string what;
        const int wrong = wrongQuarters(frame, what, &kRotated);
        std::printf("texture rotation %s, %s: %d wrong quarters%s\n",
                    reversed ? "reversed" : "as_implemented", who.c_str(), wrong, what.c_str());
        EXPECT_EQ(wrong, reversed ? 3 : 0) << who << ":" << what;
    }
}

INSTANTIATE_TEST_SUITE_P(Quad, GltfTextureRotation, ::testing::Values(false, true),
                         [](const auto& info) {
                             return std::string(info.param ? "reversed" : "as_implemented");
                         });

}  // namespace
}  // namespace texmap
