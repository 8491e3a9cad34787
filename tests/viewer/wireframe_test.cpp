// texmap render --wireframe (RendererOptions::wireframe, polygon mode LINE): the surfaces' triangle
// edges as lines, with the validation layer (and its synchronization validation) silent.
//
// Covered pixels: the written file's alpha is 1 everywhere (OffscreenTarget::frame moves the
// target's alpha into Frame::coverage), so the command-line tests count the pixels whose colour
// is not the background's (the corner pixel's; the scenes' surfaces never take that colour), and
// the in-process test counts Frame::coverage, the target's alpha.
//
// The counts come from the Vulkan specification's line rasterization ("Basic Line Segment
// Rasterization"): a 1-pixel-wide line makes, in each pixel column along its major axis, the
// fragments whose centres lie in a parallelogram of height 1 (strictLines false), or in a
// rectangle of width 1 about the segment (strictLines true). An axis-aligned line then makes one
// fragment per column; a 45-degree line at most two (the rectangle's vertical extent is sqrt 2).
// So a square of n x n covered pixels, drawn as its two triangles, has four sides of n columns
// (the ends within one column either way) and a diagonal of n columns: at least 4 (n - 3) pixels
// (the sides, sharing the corners), at most 4 (n + 1) + 2 (n + 1). Every fragment's centre is
// within half a pixel of an edge of the filled triangles, so every line pixel is at most one
// pixel (in x and y) from a pixel the filled surface covers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frame.h"
#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu_fixture.h"
#include "viewer_support.h"

namespace texmap {
namespace {

// The plane [-1,1]^2 seen straight down, its sides parallel to the image's, between pixel
// centres: 1 / (3 tan 20 deg) * 128 = 117.2 pixels from the centre, so n = 234.
const char* const kPlaneScene = R"({
  "camera": {"position": [0, 3, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 40},
  "materials": {"floor": {"kind": "tiles", "size": 0.25, "colors": ["#303030", "#d0d0d0"]}},
  "objects": [{"mesh": "plane", "material": "floor"}],
  "lights": [{"type": "directional", "direction": [0, -1, 0]}],
  "environment": {"color": [0.1, 0.1, 0.2]}
})";
constexpr int kPlaneSize = 256;

struct Rendered {
    int status = -2;
    std::string output;
    Frame frame;
};

Rendered render(const std::string& scene, const std::string& out, const std::string& size,
                bool wireframe, const std::vector<std::string>& more = {}) {
    std::vector<std::string> args = {"render", scene, "--size",     size,
                                     "--out",  out,   "--validate", "--sync-validation"};
    if (wireframe) args.push_back("--wireframe");
    args.insert(args.end(), more.begin(), more.end());
    const auto command = test::texmapCommand(args);
    auto process = test::Process::spawn(command);
    Rendered r;
    if (!process) return r;
    r.status = process->wait(test::kStepTimeout);
    r.output = test::describe(command) + "\n" + process->output();
    if (r.status == 0) {
        auto frame = readFrame(out);
        EXPECT_TRUE(frame) << out << ": " << (frame ? "" : frame.error().message);
        if (frame) r.frame = *frame;
    }
    return r;
}

// Which pixels a surface covers: from the target's alpha (Frame::coverage) when the frame has it,
// else every pixel whose colour is not the background's, the top-left corner's (a file).
std::vector<uint8_t> coverageOf(const Frame& f) {
    if (f.hasCoverage()) return f.coverage;
    std::vector<uint8_t> out(f.rgba.size());
    for (size_t i = 0; i < f.rgba.size(); ++i)
        out[i] = glm::vec3(f.rgba[i]) != glm::vec3(f.rgba[0]) ? 1 : 0;
    return out;
}

struct Coverage {
    int width = 0, height = 0;
    std::vector<uint8_t> mask;
    explicit Coverage(const Frame& f) : width(f.width), height(f.height), mask(coverageOf(f)) {}
    bool at(int x, int y) const {
        return x >= 0 && y >= 0 && x < width && y < height && mask[size_t(y) * width + x];
    }
    size_t count() const {
        size_t n = 0;
        for (uint8_t m : mask) n += m;
        return n;
    }
    bool near(int x, int y) const {  // within one pixel in x and y
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (at(x + dx, y + dy)) return true;
        return false;
    }
};

// Line pixels that have no pixel of the filled surface within one pixel.
size_t outsideTheSurface(const Coverage& lines, const Coverage& solid) {
    size_t n = 0;
    for (int y = 0; y < lines.height; ++y)
        for (int x = 0; x < lines.width; ++x) n += lines.at(x, y) && !solid.near(x, y) ? 1 : 0;
    return n;
}

// The plane's frames against the counts in the file's comment.
void expectThePlanesEdges(const Frame& lines, const Frame& solid) {
    ASSERT_EQ(lines.width, kPlaneSize);
    ASSERT_EQ(solid.width, kPlaneSize);
    const Coverage l(lines), s(solid);
    const size_t filled = s.count(), drawn = l.count();
    const double n = std::sqrt(double(filled));  // the filled square's side
    std::printf("plane %dx%d: filled %zu pixels (side %.1f), wireframe %zu pixels\n", kPlaneSize,
                kPlaneSize, filled, n, drawn);
    EXPECT_EQ(filled, size_t(234 * 234)) << "the filled square is not the one the scene places";
    EXPECT_GE(double(drawn), 4.0 * (n - 3.0)) << "fewer pixels than the square's four sides";
    EXPECT_LE(double(drawn), 6.0 * (n + 1.0)) << "more pixels than five one-pixel-wide lines";
    EXPECT_TRUE(l.near(kPlaneSize / 2, kPlaneSize / 2))
        << "no line through the centre: the diagonal the two triangles share is missing";
    EXPECT_EQ(outsideTheSurface(l, s), 0u);
}

bool sameFrame(const Frame& a, const Frame& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

void expectCleanRun(const Rendered& r) {
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("validation enabled with synchronization validation"),
              std::string::npos)
        << r.output;
}

TEST(RenderWireframe, APlaneIsItsFiveEdgesOnePixelWide) {
    test::Workspace ws;
    ws.write("plane.json", kPlaneScene);
    const std::string scene = ws.path("plane.json").string();
    const std::string size = std::to_string(kPlaneSize) + "x" + std::to_string(kPlaneSize);
    const Rendered solid = render(scene, ws.path("solid.exr").string(), size, false);
    const Rendered lines = render(scene, ws.path("lines.exr").string(), size, true);
    expectCleanRun(solid);
    expectCleanRun(lines);
    EXPECT_FALSE(sameFrame(lines.frame, solid.frame));
    expectThePlanesEdges(lines.frame, solid.frame);
}

// The same counts from the target's alpha, in process (the validation layer checked by GpuTest).
class WireframeCoverage : public test::GpuTest {};

TEST_F(WireframeCoverage, ThePlanesAlphaIsItsFiveEdges) {
    auto scene = parseScene(kPlaneScene, "plane.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto frame = [&](bool wireframe) {
        RendererOptions options;
        options.wireframe = wireframe;
        auto renderer = Renderer::create(ctx(), compiler(), *scene, options);
        EXPECT_TRUE(renderer) << renderer.error().message;
        if (!renderer) return Frame();
        auto f = captureFrame(**renderer, {kPlaneSize, kPlaneSize, 1});
        EXPECT_TRUE(f) << f.error().message;
        return f ? *f : Frame();
    };
    const Frame solid = frame(false), lines = frame(true);
    ASSERT_TRUE(lines.hasCoverage());
    ASSERT_TRUE(solid.hasCoverage());
    expectThePlanesEdges(lines, solid);
}

TEST(RenderWireframe, PhongSceneIsItsTrianglesEdgesWithinTheSurface) {
    test::Workspace ws;
    const std::string scene = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/phong.json";
    const Rendered solid = render(scene, ws.path("solid.exr").string(), "320x180", false);
    const Rendered lines = render(scene, ws.path("lines.exr").string(), "320x180", true);
    expectCleanRun(solid);
    expectCleanRun(lines);
    ASSERT_EQ(lines.frame.width, 320);
    ASSERT_EQ(solid.frame.width, 320);
    EXPECT_FALSE(sameFrame(lines.frame, solid.frame));
    const Coverage l(lines.frame), s(solid.frame);
    const size_t filled = s.count(), drawn = l.count();
    std::printf("phong.json 320x180: filled %zu pixels, wireframe %zu pixels\n", filled, drawn);
    EXPECT_GT(drawn, 0u);
    EXPECT_LT(drawn, filled);
    EXPECT_EQ(outsideTheSurface(l, s), 0u);
}

TEST(RenderWireframe, TheComputePathHasNoTrianglesToOutline) {
    test::Workspace ws;
    const std::string scene = std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/phong.json";
    const std::string out = ws.path("compute.png").string();
    const Rendered r = render(scene, out, "64x36", true, {"--path", "compute"});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("wireframe draws the rasterized surfaces' edges"), std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace texmap
