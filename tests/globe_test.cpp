// The spherical mapping's stiff places on a rendered globe: the seam where u wraps from 1 to 0
// (facing the camera, mipmapped: no line of a coarse level; the naive derivative must fail), and
// the poles seen from straight above (no NaN, within the reference's bounds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "gpu_fixture.h"
#include "scene_comparison.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// A 512x256 checker of 32 x 16 cells in two colours, written as a PNG in a temporary folder.
class CheckerFile {
  public:
    CheckerFile() {
        std::random_device rd;
        path_ = (fs::temp_directory_path() / ("texmap-checker-" + std::to_string(rd()) + ".png"))
                    .string();
        Frame f(512, 256);
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                f.at(x, y) = ((x / 16 + y / 16) & 1) ? glm::vec4(0.85f, 0.8f, 0.7f, 1.0f)
                                                     : glm::vec4(0.05f, 0.1f, 0.3f, 1.0f);
        EXPECT_TRUE(writeFrame(path_, f));
    }
    ~CheckerFile() { fs::remove(path_); }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

// The checker globe: object +x (u = 0, the seam) faces the camera on +z, the seam moved into the
// middle of a cell column (uvOffset half a cell), so that the seam pixels see one cell colour.
std::string checkerGlobe(const std::string& file, const std::string& camera) {
    return R"({"camera": )" + camera + R"(,
      "objects": [{"mesh": {"type": "sphere", "rings": 64, "segments": 128},
                   "transform": {"rotate": [-90, -90, 0]},
                   "material": {"kind": "image", "file": ")" +
           file + R"(", "mapping": "spherical", "uvOffset": [0.015625, 0.0],
                                "filter": "trilinear", "wrap": ["repeat", "clamp"]}}],
      "lights": [{"type": "directional", "direction": [0, 0, -1]}], "ambient": [0.2, 0.2, 0.2]})";
}

double luminance(const glm::vec4& c) {
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

// Seam pixels whose 5x5 neighbourhood in the reference is flat (one cell colour): each GPU pixel
// there against the median of its own 5x5 neighbourhood; returns the largest difference.
double seamMedianDeviation(const test::SceneComparison& c, int* seamPixels) {
    const Frame& gpu = c.actual;
    const int column = gpu.width / 2;
    double worst = 0;
    *seamPixels = 0;
    for (int y = 2; y < gpu.height - 2; ++y)
        for (int x = column - 1; x <= column; ++x) {
            double lo = 1e9, hi = -1e9;
            std::vector<double> window;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const double r = luminance(c.expected.at(x + dx, y + dy));
                    lo = std::min(lo, r);
                    hi = std::max(hi, r);
                    window.push_back(luminance(gpu.at(x + dx, y + dy)));
                }
            if (hi - lo > 0.05 || c.expected.region[size_t(y) * gpu.width + x] == 0) continue;
            std::nth_element(window.begin(), window.begin() + 12, window.end());
            worst = std::max(worst, std::abs(luminance(gpu.at(x, y)) - window[12]));
            ++*seamPixels;
        }
    return worst;
}

class Globe : public test::GpuTest {};

// An odd width: the seam (the image's centre line, x = width / 2) then runs through the middle of
// a column of 2x2 quads, where a finite difference of u sees it jump from 1 to 0. At an even width
// it runs along quad borders, and the naive derivative never straddles it (on lavapipe the
// sabotage failed there only while the surface pass read the material from a storage buffer: with
// it, lavapipe's finite differences of the mapped u were wrong along every triangle edge, not at
// the seam, as if its loads gave other values in a quad's helper lanes).
constexpr int kSeamWidth = 321, kSeamHeight = 180;

TEST_F(Globe, NoSeamWhereUWrapsWithMipmaps) {
    CheckerFile checker;
    auto scene = parseScene(checkerGlobe(checker.path(), R"({"position": [0, 0, 3.2], "fov": 40})"),
                            "seam.json");
    ASSERT_TRUE(scene) << scene.error().message;
    auto good = test::compareWithReference(ctx(), compiler(), *scene, kSeamWidth, kSeamHeight, 1);
    ASSERT_TRUE(good) << good.error().message;
    EXPECT_EQ(good->stats.failing, 0u) << formatStats(good->stats, CompareOptions{});
    int seamPixels = 0;
    const double deviation = seamMedianDeviation(*good, &seamPixels);
    EXPECT_GT(seamPixels, 60) << "the seam crosses the globe";
    EXPECT_LE(deviation, 0.05) << "a seam line differs from its neighbourhood";

    // Sabotage: the finite difference of the wrapped u (a naive shader) takes the coarsest level
    // along the seam, which both checks catch.
    RendererOptions naive;
    naive.defects = {"seam-raw-derivative"};
    auto bad =
        test::compareWithReference(ctx(), compiler(), *scene, kSeamWidth, kSeamHeight, 1, naive);
    ASSERT_TRUE(bad) << bad.error().message;
    const double badDeviation = seamMedianDeviation(*bad, &seamPixels);
    std::printf("seam: median deviation %.4f, with the naive derivative %.4f (%zu failing)\n",
                deviation, badDeviation, bad->stats.failing);
    EXPECT_GT(badDeviation, 0.05);
    EXPECT_GT(bad->stats.failing, 60u);
    std::printf("  with the naive derivative: %zu failing in the texture rule's pixels\n",
                bad->stats.ruleFailing[2]);
    // The wrong LOD is the texture rule's to catch [163 failing, 162 in its pixels, written].
    EXPECT_GT(bad->stats.ruleFailing[2], 60u) << "not caught inside the texture rule's pixels";
}

// Straight down at each pole (and up at the other from below): no NaN, within the bounds.
TEST_F(Globe, PolesFromStraightAbove) {
    CheckerFile checker;
    for (const char* camera : {R"({"position": [0, 3.0, 0], "up": [0, 0, -1], "fov": 40})",
                               R"({"position": [0, -3.0, 0], "up": [0, 0, 1], "fov": 40})"}) {
        auto scene = parseScene(checkerGlobe(checker.path(), camera), "pole.json");
        ASSERT_TRUE(scene) << scene.error().message;
        auto result = test::compareWithReference(ctx(), compiler(), *scene, 160, 160, 1);
        ASSERT_TRUE(result) << result.error().message;
        size_t nan = 0;
        for (const glm::vec4& p : result->actual.rgba)
            nan += std::isnan(p.r) || std::isnan(p.g) || std::isnan(p.b) ? 1 : 0;
        EXPECT_EQ(nan, 0u) << camera;
        EXPECT_EQ(result->stats.failing, 0u) << camera << "\n"
                                             << formatStats(result->stats, CompareOptions{});
        EXPECT_GT(result->stats.coveredExpected, 160u * 160u / 4);
    }
}

}  // namespace
}  // namespace texmap
