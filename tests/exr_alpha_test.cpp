// The alpha of a written capture (docs/input-rules.md, "EXR alpha"): an EXR carries the coverage,
// 1 where a surface is drawn and 0 for the background (the fraction of the samples with --spp),
// from `render` (the GPU, both paths) and `reference` (the CPU) alike; a PNG is opaque. Each file
// is read back with OpenImageIO, not with texmap's own reader.
#include <OpenImageIO/imageio.h>

#include <set>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace texmap {
namespace {

// A sphere in the middle of the frame over a coloured background: the corners show only the
// background, the centre only the sphere.
const char* kScene = R"({"camera": {"position": [0, 0, 5], "fov": 40},
  "objects": [{"mesh": {"type": "sphere", "rings": 16, "segments": 32},
               "material": {"kind": "tiles", "size": 1, "colors": [[1, 0, 0], [0, 1, 0]]}}],
  "ambient": [1, 1, 1], "environment": {"color": [0.3, 0.2, 0.1]}})";

struct Image {
    int width = 0, height = 0, channels = 0, alphaChannel = -1;
    OIIO::TypeDesc format;
    std::vector<float> pixels;
    float alpha(int x, int y) const {
        return pixels[(size_t(y) * width + x) * channels + size_t(alphaChannel)];
    }
};

Image readWithOiio(const std::string& path) {
    Image image;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        ADD_FAILURE() << path << ": " << OIIO::geterror();
        return image;
    }
    const OIIO::ImageSpec& spec = in->spec();
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.alphaChannel = spec.alpha_channel;
    image.format = spec.channelformat(0);
    image.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(
        in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()));
    return image;
}

class ExrAlpha : public test::CliTest {
  protected:
    // Renders (or references) the scene at 32x24 with 16 samples per pixel (4 x 4) to `out`.
    Image capture(const std::string& command, const std::string& file,
                  const std::string& options = "") {
        const std::string scene = write("sphere.json", kScene), out = path(file);
        const test::CommandResult run = test::runTexmap(
            command + " '" + scene + "' --size 32x24 --spp 16 " + options + " --out '" + out + "'");
        EXPECT_EQ(run.exitCode, 0) << run.output;
        return readWithOiio(out);
    }
    // Background corners 0, the centre 1, and partly covered silhouette pixels n / 16.
    static void expectCoverage(const Image& image) {
        ASSERT_EQ(image.alphaChannel, 3);
        ASSERT_EQ(image.width, 32);
        for (auto [x, y] : {std::pair{0, 0}, {31, 0}, {0, 23}, {31, 23}})
            EXPECT_EQ(image.alpha(x, y), 0.0f) << "background at " << x << ", " << y;
        EXPECT_EQ(image.alpha(16, 12), 1.0f) << "the sphere's centre";
        std::set<float> partial;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float a = image.alpha(x, y);
                EXPECT_EQ(a * 16.0f, float(int(a * 16.0f))) << "not n / 16 at " << x << ", " << y;
                if (a > 0.0f && a < 1.0f) partial.insert(a);
            }
        EXPECT_GT(partial.size(), 1u) << "no silhouette pixels with partial coverage";
    }
};

TEST_F(ExrAlpha, RenderWritesCoverage) {
    const Image image = capture("render", "gpu.exr");
    EXPECT_EQ(image.format, OIIO::TypeDesc::HALF);
    expectCoverage(image);
}

TEST_F(ExrAlpha, TheComputePathWritesCoverage) {
    expectCoverage(capture("render", "compute.exr", "--path compute"));
}

TEST_F(ExrAlpha, ReferenceWritesCoverage) {
    const Image image = capture("reference", "cpu.exr");
    EXPECT_EQ(image.format, OIIO::TypeDesc::FLOAT);  // with the bounds' channels
    expectCoverage(image);
}

TEST_F(ExrAlpha, APngIsOpaque) {
    const Image image = capture("render", "gpu.png");
    ASSERT_EQ(image.alphaChannel, 3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.alpha(x, y), 1.0f) << x << ", " << y;
}

}  // namespace
}  // namespace texmap
