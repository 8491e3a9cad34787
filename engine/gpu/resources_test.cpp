#include "resources.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/json_reader.h"
#include "gpu_fixture.h"

namespace texmap {
namespace {

class Resources : public test::GpuTest {};

std::vector<uint8_t> randomBytes(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<uint8_t> v(n);
    for (auto& b : v) b = uint8_t(rng() & 0xff);
    return v;
}

TEST_F(Resources, TwoDimensionalRoundTripIsExact) {
    ImageDesc d{"7x5 rgba8",
                ImageKind::Image2D,
                VK_FORMAT_R8G8B8A8_UNORM,
                7,
                5,
                1,
                1,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    auto image = createImage(ctx(), d);
    ASSERT_TRUE(image) << image.error().message;
    auto texels = randomBytes(7 * 5 * 4, 1);
    ASSERT_TRUE(uploadImage(ctx(), *image, texels.data(), texels.size()));
    auto back = readImage(ctx(), *image, 0);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, texels);
}

TEST_F(Resources, VolumeRoundTripIsExact) {
    ImageDesc d{"3x7x5 rgba32f",
                ImageKind::Image3D,
                VK_FORMAT_R32G32B32A32_SFLOAT,
                3,
                7,
                5,
                1,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    auto image = createImage(ctx(), d);
    ASSERT_TRUE(image) << image.error().message;
    std::vector<float> texels(3 * 7 * 5 * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = float(i) * 0.37f - 11.0f;
    ASSERT_TRUE(uploadImage(ctx(), *image, texels.data(), texels.size() * 4));
    auto back = readImage(ctx(), *image, 0);
    ASSERT_TRUE(back) << back.error().message;
    ASSERT_EQ(back->size(), texels.size() * 4);
    EXPECT_EQ(std::memcmp(back->data(), texels.data(), back->size()), 0);
}

TEST_F(Resources, CubeFacesKeepTheirOrder) {
    ImageDesc d{"cube 4",
                ImageKind::Cube,
                VK_FORMAT_R8G8B8A8_UNORM,
                4,
                4,
                1,
                1,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    auto image = createImage(ctx(), d);
    ASSERT_TRUE(image) << image.error().message;
    std::vector<uint8_t> texels(6 * 4 * 4 * 4);
    for (size_t face = 0; face < 6; ++face)
        for (size_t i = 0; i < 64; ++i) texels[face * 64 + i] = uint8_t(face * 40 + i % 4);
    ASSERT_TRUE(uploadImage(ctx(), *image, texels.data(), texels.size()));
    auto back = readImage(ctx(), *image, 0);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, texels);
}

// Mip level l+1 is a linear blit of level l. The spec's blit samples the source at the
// destination texel centres scaled into the source, (x + 0.5) * sw / dw, with linear filtering
// (texel centres at +0.5, clamp to edge). For an exact halving that is the 2x2 mean. Tolerance:
// 1/255 for the float->UNORM rounding the spec allows, plus 1/255 for the filter weights'
// subTexelPrecisionBits (8 on lavapipe: weight error <= 2^-9 per axis times a texel range <= 1).
double blitTexel(const std::vector<double>& src, int sw, int sh, int dw, int dh, int x, int y,
                 int c) {
    const double u = (x + 0.5) * sw / dw - 0.5, v = (y + 0.5) * sh / dh - 0.5;
    const int i0 = int(std::floor(u)), j0 = int(std::floor(v));
    const double a = u - i0, b = v - j0;
    auto at = [&](int i, int j) {
        i = std::clamp(i, 0, sw - 1);
        j = std::clamp(j, 0, sh - 1);
        return src[(size_t(j) * sw + i) * 4 + c];
    };
    return (1 - a) * (1 - b) * at(i0, j0) + a * (1 - b) * at(i0 + 1, j0) +
           (1 - a) * b * at(i0, j0 + 1) + a * b * at(i0 + 1, j0 + 1);
}

void checkMipChain(Context& ctx, uint32_t w, uint32_t h) {
    ImageDesc d{"mips",
                ImageKind::Image2D,
                VK_FORMAT_R8G8B8A8_UNORM,
                w,
                h,
                1,
                0,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    auto image = createImage(ctx, d);
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_EQ(image->desc.mipLevels, fullMipCount(w, h));
    auto texels = randomBytes(size_t(w) * h * 4, w * 31 + h);
    ASSERT_TRUE(uploadImage(ctx, *image, texels.data(), texels.size()));
    // The expectation of level l+1 is computed from the GPU's level l, so errors do not compound.
    for (uint32_t level = 1; level < image->desc.mipLevels; ++level) {
        auto above = readImage(ctx, *image, level - 1);
        auto got = readImage(ctx, *image, level);
        ASSERT_TRUE(above && got);
        const int sw = std::max(1u, w >> (level - 1)), sh = std::max(1u, h >> (level - 1));
        const int dw = std::max(1u, w >> level), dh = std::max(1u, h >> level);
        std::vector<double> src(above->begin(), above->end());
        for (auto& s : src) s /= 255.0;
        for (int y = 0; y < dh; ++y)
            for (int x = 0; x < dw; ++x)
                for (int c = 0; c < 4; ++c) {
                    const double want = blitTexel(src, sw, sh, dw, dh, x, y, c);
                    const double have = (*got)[(size_t(y) * dw + x) * 4 + c] / 255.0;
                    ASSERT_NEAR(have, want, 2.0 / 255.0 + 1e-9)
                        << w << "x" << h << " level " << level << " texel (" << x << "," << y
                        << ") channel " << c;
                }
    }
}

TEST_F(Resources, MipChainPowerOfTwoIsTheBoxMean) {
    checkMipChain(ctx(), 16, 8);
}
TEST_F(Resources, MipChainNonPowerOfTwoFollowsTheBlitRule) {
    checkMipChain(ctx(), 7, 5);
}

// sRGB images are filtered in linear space: a level-1 texel of alternating 0/255 texels is
// linear 0.5, i.e. encoded 0.7354 * 255 = 187.5, not the naive byte mean 127.5.
TEST_F(Resources, SrgbMipsAreFilteredInLinearSpace) {
    ImageDesc d{"srgb",
                ImageKind::Image2D,
                VK_FORMAT_R8G8B8A8_SRGB,
                2,
                2,
                1,
                0,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT};
    auto image = createImage(ctx(), d);
    ASSERT_TRUE(image) << image.error().message;
    const std::vector<uint8_t> texels = {0,   0,   0,   255, 255, 255, 255, 255,
                                         255, 255, 255, 255, 0,   0,   0,   255};
    ASSERT_TRUE(uploadImage(ctx(), *image, texels.data(), texels.size()));
    auto level1 = readImage(ctx(), *image, 1);
    ASSERT_TRUE(level1);
    const double expected = 255.0 * linearToSrgb(0.5);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR((*level1)[c], expected, 1.0) << "channel " << c;
}

TEST_F(Resources, OversizedImagesNameTheLimit) {
    const VkPhysicalDeviceLimits& limits = ctx().limits();
    ImageDesc wide{"wide.png", ImageKind::Image2D, VK_FORMAT_R8G8B8A8_SRGB,
                   limits.maxImageDimension2D + 1, 1};
    auto a = createImage(ctx(), wide);
    ASSERT_FALSE(a);
    EXPECT_NE(a.error().message.find("maxImageDimension2D"), std::string::npos)
        << a.error().message;
    EXPECT_NE(a.error().message.find("wide.png"), std::string::npos);
    ImageDesc deep{
        "deep", ImageKind::Image3D, VK_FORMAT_R8G8B8A8_UNORM, 2, 2, limits.maxImageDimension3D + 1};
    auto b = createImage(ctx(), deep);
    ASSERT_FALSE(b);
    EXPECT_NE(b.error().message.find("maxImageDimension3D"), std::string::npos)
        << b.error().message;
    ImageDesc cube{"cube", ImageKind::Cube, VK_FORMAT_R8G8B8A8_UNORM,
                   limits.maxImageDimensionCube + 1, limits.maxImageDimensionCube + 1};
    auto c = createImage(ctx(), cube);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().message.find("maxImageDimensionCube"), std::string::npos)
        << c.error().message;
}

TEST(MipCount, FollowsTheSpec) {
    EXPECT_EQ(fullMipCount(1, 1), 1u);
    EXPECT_EQ(fullMipCount(2, 1), 2u);
    EXPECT_EQ(fullMipCount(7, 5), 3u);
    EXPECT_EQ(fullMipCount(256, 3), 9u);
    EXPECT_EQ(fullMipCount(4, 4, 63), 6u);
}

}  // namespace
}  // namespace texmap
