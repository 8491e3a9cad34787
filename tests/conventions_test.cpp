// Conventions pinned by known answers (issue 20, part 5; docs/conventions.md): what a frame must
// show is worked out here from the specs and the lecture's formulas, without the code under test,
// and both renderers (the GPU and the CPU reference) are held to it. A convention error made on
// both sides passes every GPU-vs-reference comparison by construction; each sabotage below is
// such an error, applied to both renderers at once through the scene they share, and must fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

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

}  // namespace
}  // namespace texmap
