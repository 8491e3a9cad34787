#include "core/texture_image.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/json_reader.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

class TextureImageLoad : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("texmap_texture_test_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // Writes w x h pixels of `nch` channels of `type` with OIIO; returns the path.
    std::string write(const std::string& name, int w, int h, int nch, OIIO::TypeDesc type,
                      const void* data) {
        const std::string p = path(name);
        auto out = OIIO::ImageOutput::create(p);
        EXPECT_TRUE(out) << OIIO::geterror();
        if (!out) return p;
        OIIO::ImageSpec spec(w, h, nch, type);
        if (nch == 2 || nch == 4) spec.alpha_channel = nch - 1;
        spec.attribute("oiio:UnassociatedAlpha", 1);
        EXPECT_TRUE(out->open(p, spec)) << out->geterror();
        EXPECT_TRUE(out->write_image(type, data)) << out->geterror();
        EXPECT_TRUE(out->close());
        return p;
    }
    fs::path dir_;
};

std::vector<float> floats(const texmap::TextureImage& img) {
    std::vector<float> f(img.texels.size() / sizeof(float));
    std::memcpy(f.data(), img.texels.data(), img.texels.size());
    return f;
}

TEST_F(TextureImageLoad, Rgb8PngKeepsBytesAndAddsAlpha) {
    const uint8_t px[2 * 2 * 3] = {0, 1, 2, 100, 128, 255, 7, 77, 177, 255, 254, 253};
    const std::string p = write("rgb.png", 2, 2, 3, OIIO::TypeDesc::UINT8, px);
    auto img = loadTextureImage(p, ColorRole::Color);
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->source, p);
    EXPECT_EQ(img->width, 2);
    EXPECT_EQ(img->height, 2);
    EXPECT_EQ(img->format, TexelFormat::Rgba8Srgb);
    ASSERT_EQ(img->texels.size(), 16u);
    for (int i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(img->texels[i * 4 + c], px[i * 3 + c]);
        EXPECT_EQ(img->texels[i * 4 + 3], 255);
    }
    EXPECT_EQ(img->sanitizedTexels, 0u);

    auto data = loadTextureImage(p, ColorRole::Data);
    ASSERT_TRUE(data);
    EXPECT_EQ(data->format, TexelFormat::Rgba8Unorm);
    EXPECT_EQ(data->texels, img->texels);
}

TEST_F(TextureImageLoad, Rgba8PngAlphaIsNotPremultiplied) {
    const uint8_t px[4] = {200, 100, 50, 64};
    auto img =
        loadTextureImage(write("rgba.png", 1, 1, 4, OIIO::TypeDesc::UINT8, px), ColorRole::Color);
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->texels, std::vector<uint8_t>(px, px + 4));
}

TEST_F(TextureImageLoad, GreyAndGreyAlphaAreReplicated) {
    const uint8_t grey[2] = {10, 240};
    auto g =
        loadTextureImage(write("grey.png", 2, 1, 1, OIIO::TypeDesc::UINT8, grey), ColorRole::Color);
    ASSERT_TRUE(g) << g.error().message;
    EXPECT_EQ(g->texels, (std::vector<uint8_t>{10, 10, 10, 255, 240, 240, 240, 255}));

    const uint8_t ga[4] = {10, 20, 240, 250};
    auto a = loadTextureImage(write("ga.png", 2, 1, 2, OIIO::TypeDesc::UINT8, ga), ColorRole::Data);
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_EQ(a->format, TexelFormat::Rgba8Unorm);
    EXPECT_EQ(a->texels, (std::vector<uint8_t>{10, 10, 10, 20, 240, 240, 240, 250}));
}

TEST_F(TextureImageLoad, ExrFloatIsSanitised) {
    const float inf = std::numeric_limits<float>::infinity();
    const float px[4 * 4] = {0.5f,          2.0f,  100.0f, 1.0f,  // ordinary HDR texel
                             std::nanf(""), 0.25f, 0.0f,   1.0f,
                             inf,           -inf,  1.0f,   1.0f,  // one texel, two bad channels
                             -3.0f,         0.0f,  0.0f,   0.5f};
    const std::string p = write("hdr.exr", 2, 2, 4, OIIO::TypeDesc::FLOAT, px);
    auto img = loadTextureImage(p, ColorRole::Color);  // Color: float files stay linear
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->format, TexelFormat::Rgba32Float);
    EXPECT_EQ(img->sanitizedTexels, 2u);
    ASSERT_EQ(img->texels.size(), 4u * 16u);
    std::vector<float> f = floats(*img);
    for (float v : f) EXPECT_TRUE(std::isfinite(v));
    const float expected[16] = {0.5f,  2.0f,   100.0f, 1.0f, 0.0f,  0.25f, 0.0f, 1.0f,
                                65504, -65504, 1.0f,   1.0f, -3.0f, 0.0f,  0.0f, 0.5f};
    for (int i = 0; i < 16; ++i) EXPECT_EQ(f[i], expected[i]) << i;
}

TEST_F(TextureImageLoad, HalfExrRgbGetsAlphaOne) {
    const float px[3] = {0.125f, 4.0f, 0.0f};
    auto out = OIIO::ImageOutput::create(path("half.exr"));
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path("half.exr"), OIIO::ImageSpec(1, 1, 3, OIIO::TypeDesc::HALF)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px));
    ASSERT_TRUE(out->close());
    auto img = loadTextureImage(path("half.exr"), ColorRole::Color);
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->format, TexelFormat::Rgba32Float);
    EXPECT_EQ(floats(*img), (std::vector<float>{0.125f, 4.0f, 0.0f, 1.0f}));
}

TEST_F(TextureImageLoad, SixteenBitPngIsDecodedForColourOnly) {
    const uint16_t px[4] = {0, 32768, 65535, 65535};  // grey + alpha
    const std::string p = write("deep.png", 2, 1, 2, OIIO::TypeDesc::UINT16, px);
    auto colour = loadTextureImage(p, ColorRole::Color);
    ASSERT_TRUE(colour) << colour.error().message;
    EXPECT_EQ(colour->format, TexelFormat::Rgba32Float);
    std::vector<float> c = floats(*colour);
    EXPECT_EQ(c[0], 0.0f);
    EXPECT_EQ(c[3], float(32768.0 / 65535.0));  // alpha is never decoded
    EXPECT_NEAR(c[4], 1.0f, 1e-6);
    EXPECT_EQ(c[7], 1.0f);

    const uint16_t mid[1] = {32768};
    auto grey = write("mid.png", 1, 1, 1, OIIO::TypeDesc::UINT16, mid);
    auto lin = loadTextureImage(grey, ColorRole::Color);
    auto raw = loadTextureImage(grey, ColorRole::Data);
    ASSERT_TRUE(lin && raw);
    const double v = 32768.0 / 65535.0;
    EXPECT_NEAR(floats(*lin)[0], srgbToLinear(v), 1e-6);
    EXPECT_NEAR(floats(*raw)[0], v, 1e-6);
    EXPECT_EQ(floats(*raw)[3], 1.0f);
}

TEST_F(TextureImageLoad, MoreThanFourChannelsKeepsTheFirstFour) {
    const uint8_t px[5] = {1, 2, 3, 4, 5};
    auto img =
        loadTextureImage(write("five.tif", 1, 1, 5, OIIO::TypeDesc::UINT8, px), ColorRole::Color);
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->texels, (std::vector<uint8_t>{1, 2, 3, 4}));
}

TEST_F(TextureImageLoad, MissingFileNamesThePath) {
    const std::string p = path("nope.png");
    auto img = loadTextureImage(p, ColorRole::Color);
    ASSERT_FALSE(img);
    EXPECT_NE(img.error().message.find(p + ": cannot open image"), std::string::npos)
        << img.error().message;
}

TEST_F(TextureImageLoad, UnreadableFileNamesThePath) {
    const std::string p = path("broken.png");
    std::ofstream(p) << "not an image at all";
    auto img = loadTextureImage(p, ColorRole::Color);
    ASSERT_FALSE(img);
    EXPECT_NE(img.error().message.find(p + ": cannot open image"), std::string::npos)
        << img.error().message;
}

TEST(TextureImageFormat, NamesAndSizes) {
    EXPECT_EQ(bytesPerTexel(TexelFormat::Rgba8Srgb), 4u);
    EXPECT_EQ(bytesPerTexel(TexelFormat::Rgba8Unorm), 4u);
    EXPECT_EQ(bytesPerTexel(TexelFormat::Rgba32Float), 16u);
    EXPECT_STREQ(texelFormatName(TexelFormat::Rgba8Srgb), "rgba8-srgb");
    EXPECT_STREQ(texelFormatName(TexelFormat::Rgba32Float), "rgba32-float");
}

}  // namespace
}  // namespace texmap
