// Hardware and lecture texture lookups on the GPU, checked like the Khronos CTS: a result passes
// when it lies within the colour threshold (2/255 nearest, 4/255 filtered, RGBA8) of a result that
// is legal under the device's subTexelPrecisionBits and mipmapPrecisionBits and the LOD interval
// (engine/reference/lookup_verifier.h). Zero failing lookups are allowed.
#include "texture_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gpu_fixture.h"
#include "reference/lookup_verifier.h"
#include "reference/sampler.h"

namespace texmap {
namespace {

namespace ref = reference;

struct Filtering {
    const char* name;
    VkFilter mag, min;
    VkSamplerMipmapMode mip;
};

const Filtering kFilterings[] = {
    {"nearest", VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST},
    {"bilinear", VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST},
    {"trilinear", VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR},
    {"nearest-mag linear-min", VK_FILTER_NEAREST, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR},
};

const std::pair<VkSamplerAddressMode, ref::Wrap> kWraps[] = {
    {VK_SAMPLER_ADDRESS_MODE_REPEAT, ref::Wrap::Repeat},
    {VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT, ref::Wrap::MirroredRepeat},
    {VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, ref::Wrap::ClampToEdge},
    {VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, ref::Wrap::ClampToBorder},
    {VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE, ref::Wrap::MirrorClampToEdge},
};

ref::Filter toRef(VkFilter f) {
    return f == VK_FILTER_NEAREST ? ref::Filter::Nearest : ref::Filter::Linear;
}

class TextureLookups : public test::GpuTest {
  protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        auto probe = TextureProbe::create(ctx(), compiler());
        ASSERT_TRUE(probe) << probe.error().message;
        probe_ = std::move(probe).value();
        precision_.subTexelBits = int(ctx().limits().subTexelPrecisionBits);
        precision_.mipmapBits = int(ctx().limits().mipmapPrecisionBits);
    }

    // Random RGBA8 texels; the reference gets the GPU's own mip levels back.
    ref::Texture upload(ImageKind kind, uint32_t w, uint32_t h, uint32_t d, bool mipmaps,
                        uint32_t seed) {
        std::mt19937 rng(seed);
        std::vector<uint8_t> texels(size_t(w) * h * d * 4);
        for (auto& t : texels) t = uint8_t(rng() & 0xff);
        auto levels = probe_->setTexture(kind, w, h, d, texels, mipmaps);
        EXPECT_TRUE(levels) << levels.error().message;
        ref::Texture t;
        t.kind =
            kind == ImageKind::Image3D ? ref::Texture::Kind::Image3D : ref::Texture::Kind::Image2D;
        for (size_t l = 0; levels && l < levels->size(); ++l) {
            ref::TextureLevel level;
            level.width = std::max(1u, w >> l);
            level.height = std::max(1u, h >> l);
            level.depth = std::max(1u, d >> l);
            for (size_t i = 0; i < (*levels)[l].size(); i += 4)
                level.texels.push_back(glm::dvec4((*levels)[l][i], (*levels)[l][i + 1],
                                                  (*levels)[l][i + 2], (*levels)[l][i + 3]) /
                                       255.0);
            t.levels.push_back(std::move(level));
        }
        return t;
    }

    // Runs the lookups and counts the ones the verifier rejects (printing the first few).
    int countIllegal(ProbeMode mode, const ProbeSampler& ps, const ref::Texture& t,
                     const std::vector<ProbeLookup>& lookups, const char* label) {
        auto results = probe_->run(mode, ps, lookups);
        EXPECT_TRUE(results) << results.error().message;
        if (!results) return int(lookups.size());
        ref::SamplerState s;
        s.magFilter = toRef(ps.magFilter);
        s.minFilter = toRef(ps.minFilter);
        s.mipmapMode = t.levels.size() == 1                              ? ref::MipmapMode::None
                       : ps.mipmapMode == VK_SAMPLER_MIPMAP_MODE_NEAREST ? ref::MipmapMode::Nearest
                                                                         : ref::MipmapMode::Linear;
        auto wrapOf = [](VkSamplerAddressMode m) {
            for (const auto& [vk, r] : kWraps)
                if (vk == m) return r;
            return ref::Wrap::Repeat;
        };
        s.wrapU = wrapOf(ps.wrapU);
        s.wrapV = wrapOf(ps.wrapV);
        s.wrapW = wrapOf(ps.wrapW);
        s.lodBias = ps.lodBias;
        s.minLod = ps.minLod;
        s.maxLod = ps.maxLod;
        ref::LookupPrecision p = precision_;
        const bool allNearest =
            ps.magFilter == VK_FILTER_NEAREST && ps.minFilter == VK_FILTER_NEAREST &&
            (t.levels.size() == 1 || ps.mipmapMode == VK_SAMPLER_MIPMAP_MODE_NEAREST);
        p.colorThreshold = glm::dvec4(allNearest ? 2.0 / 255.0 : 4.0 / 255.0);
        int illegal = 0;
        for (size_t i = 0; i < lookups.size(); ++i) {
            const ProbeLookup& l = lookups[i];
            const glm::dvec3 coord(l.coord);
            std::pair<double, double> lod;
            if (mode == ProbeMode::Grad2D || mode == ProbeMode::Grad3D) {
                lod = ref::lodInterval(t, s, glm::dvec3(l.dx), glm::dvec3(l.dy));
            } else {
                const double lambda = ref::finalLod(s, l.coord.w);
                lod = {lambda, lambda};
            }
            const ref::Verdict v = ref::verifyLookup(t, s, coord, ref::widenLodRange(lod, p),
                                                     glm::dvec4((*results)[i]), p);
            if (!v.legal) {
                if (++illegal <= 3)
                    ADD_FAILURE() << label << ": lookup " << i << " at (" << coord.x << ", "
                                  << coord.y << ", " << coord.z << ") lod " << l.coord.w
                                  << " gave (" << (*results)[i].r << ", " << (*results)[i].g << ", "
                                  << (*results)[i].b << "), distance " << v.distance;
            }
        }
        return illegal;
    }

    std::unique_ptr<TextureProbe> probe_;
    ref::LookupPrecision precision_;
};

std::vector<ProbeLookup> randomLookups(int count, uint32_t seed, float lo, float hi,
                                       std::vector<float> lods, bool threeD) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(lo, hi);
    std::vector<ProbeLookup> out;
    for (int i = 0; i < count; ++i) {
        ProbeLookup l{};
        l.coord = glm::vec4(u(rng), u(rng), threeD ? u(rng) : 0.0f, lods[size_t(i) % lods.size()]);
        out.push_back(l);
    }
    return out;
}

// Every filter x every wrap mode, magnified and minified, coordinates beyond [0, 1], one test per
// size: non-power-of-two sizes and 1x1.
class TextureLookupSizes : public TextureLookups,
                           public ::testing::WithParamInterface<std::pair<uint32_t, uint32_t>> {};

TEST_P(TextureLookupSizes, EveryFilterAndWrapMode2D) {
    const auto [w, h] = GetParam();
    int total = 0, illegal = 0;
    const ref::Texture t = upload(ImageKind::Image2D, w, h, 1, true, w * 131 + h);
    for (const Filtering& f : kFilterings)
        for (const auto& [vkWrap, refWrap] : kWraps) {
            if (vkWrap == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE &&
                !ctx().mirrorClampToEdge())
                continue;
            ProbeSampler s;
            s.magFilter = f.mag;
            s.minFilter = f.min;
            s.mipmapMode = f.mip;
            s.wrapU = s.wrapV = vkWrap;
            const auto lookups =
                randomLookups(256, w + h, -1.5f, 2.5f, {-1.0f, 0.0f, 0.4f, 1.3f, 2.7f}, false);
            const std::string label = std::string(f.name) + " " + std::to_string(w) + "x" +
                                      std::to_string(h) + " wrap " + std::to_string(int(refWrap));
            illegal += countIllegal(ProbeMode::Lod2D, s, t, lookups, label.c_str());
            total += int(lookups.size());
        }
    std::printf(
        "%ux%u: %d lookups, %d outside the legal set (subTexelPrecisionBits %d, "
        "mipmapPrecisionBits %d)\n",
        w, h, total, illegal, precision_.subTexelBits, precision_.mipmapBits);
    EXPECT_EQ(illegal, 0);
}

INSTANTIATE_TEST_SUITE_P(Sizes, TextureLookupSizes,
                         ::testing::Values(std::make_pair(1u, 1u), std::make_pair(3u, 7u),
                                           std::make_pair(31u, 55u), std::make_pair(127u, 99u)),
                         [](const auto& param) {
                             return std::to_string(param.param.first) + "x" +
                                    std::to_string(param.param.second);
                         });

TEST_F(TextureLookups, GradientsSelectTheLodInterval) {
    const ref::Texture t = upload(ImageKind::Image2D, 64, 48, 1, true, 5);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-1.0f, 2.0f), g(-0.2f, 0.2f);
    std::vector<ProbeLookup> lookups;
    for (int i = 0; i < 512; ++i) {
        ProbeLookup l{};
        l.coord = glm::vec4(u(rng), u(rng), 0.0f, 0.0f);
        const float scale = std::ldexp(1.0f, -int(i % 9));  // from 5x minified to magnified
        l.dx = glm::vec4(g(rng) * scale, g(rng) * scale, 0.0f, 0.0f);
        l.dy = glm::vec4(g(rng) * scale, g(rng) * scale, 0.0f, 0.0f);
        lookups.push_back(l);
    }
    int illegal = 0;
    for (const Filtering& f : kFilterings) {
        ProbeSampler s;
        s.magFilter = f.mag;
        s.minFilter = f.min;
        s.mipmapMode = f.mip;
        illegal += countIllegal(ProbeMode::Grad2D, s, t, lookups, f.name);
    }
    EXPECT_EQ(illegal, 0);
}

TEST_F(TextureLookups, LodBiasAndClamps) {
    const ref::Texture t = upload(ImageKind::Image2D, 32, 32, 1, true, 17);
    const auto lookups =
        randomLookups(256, 3, -0.5f, 1.5f, {-2.0f, 0.0f, 0.8f, 1.5f, 4.0f, 9.0f}, false);
    int illegal = 0;
    for (float bias : {1.0f, -2.0f, 0.8f, -0.5f}) {
        ProbeSampler s;
        s.lodBias = bias;
        s.minLod = 0.5f;
        s.maxLod = 3.25f;
        illegal +=
            countIllegal(ProbeMode::Lod2D, s, t, lookups, ("bias " + std::to_string(bias)).c_str());
    }
    EXPECT_EQ(illegal, 0);
}

TEST_F(TextureLookups, VolumesTrilinearInUVW) {
    int illegal = 0;
    for (uint32_t n : {3u, 63u}) {
        const uint32_t w = n, h = n == 3 ? 7 : n, d = n == 3 ? 5 : n;
        const ref::Texture t = upload(ImageKind::Image3D, w, h, d, false, n);
        for (const Filtering& f : {kFilterings[0], kFilterings[1]})
            for (const auto& [vkWrap, refWrap] : kWraps) {
                if (vkWrap == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE &&
                    !ctx().mirrorClampToEdge())
                    continue;
                ProbeSampler s;
                s.magFilter = f.mag;
                s.minFilter = f.min;
                s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
                s.wrapU = s.wrapV = s.wrapW = vkWrap;
                const auto lookups = randomLookups(128, n, -1.2f, 2.2f, {0.0f}, true);
                illegal += countIllegal(ProbeMode::Lod3D, s, t, lookups, f.name);
            }
    }
    EXPECT_EQ(illegal, 0);
}

// The lecture's nearest over texelFetch: u exactly 1.0, -0.0, the float just below 1.0 and a tiny
// negative u (where u - floor(u) rounds to 1.0) keep the index in [0, w - 1], and it agrees with
// the hardware's nearest with REPEAT (the same texel).
TEST_F(TextureLookups, LectureNearestIndexStaysInRangeAndMatchesRepeat) {
    for (uint32_t w : {1u, 3u, 256u}) {
        const ref::Texture t = upload(ImageKind::Image2D, w, 2, 1, false, w);
        std::vector<ProbeLookup> lookups;
        for (float u :
             {1.0f, -0.0f, std::nextafter(1.0f, 0.0f), -1e-9f, -1e-30f, 3.0f, 0.5f, -2.25f}) {
            ProbeLookup l{};
            l.coord = glm::vec4(u, 0.25f, 0.0f, 0.0f);
            lookups.push_back(l);
        }
        auto lecture = probe_->run(ProbeMode::LectureNearest, ProbeSampler{}, lookups);
        ProbeSampler nearest;
        nearest.magFilter = nearest.minFilter = VK_FILTER_NEAREST;
        nearest.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        auto hardware = probe_->run(ProbeMode::Lod2D, nearest, lookups);
        ASSERT_TRUE(lecture && hardware);
        for (size_t i = 0; i < lookups.size(); ++i) {
            const float u = lookups[i].coord.x;
            const int index = ref::lectureNearestIndexFloat(u, int(w));
            EXPECT_GE(index, 0);
            EXPECT_LT(index, int(w));
            const glm::dvec4 expected = ref::lectureNearest(t.levels[0], u, 0.25);
            for (int c = 0; c < 4; ++c) {
                EXPECT_NEAR((*lecture)[i][c], expected[c], 1e-6) << "w " << w << " u " << u;
                // Vulkan nearest: i = floor(u * w) wrapped; identical except where u * w rounds.
                EXPECT_NEAR((*hardware)[i][c], (*lecture)[i][c], 1e-6) << "w " << w << " u " << u;
            }
        }
    }
}

// The lecture's bilinear (texel centres at +0.5, REPEAT) against its double twin (float weights:
// 1/255), and against the hardware's bilinear, which quantises its weights to
// subTexelPrecisionBits: the two differ by design by at most that quantisation, within 4/255.
TEST_F(TextureLookups, LectureBilinearAndTrilinearAgreeWithTheReferenceAndTheSampler) {
    const ref::Texture t = upload(ImageKind::Image2D, 31, 55, 1, true, 77);
    const auto lookups = randomLookups(512, 4, -2.0f, 3.0f, {0.0f}, false);
    auto lecture = probe_->run(ProbeMode::LectureBilinear, ProbeSampler{}, lookups);
    ProbeSampler bilinear;
    bilinear.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    auto hardware = probe_->run(ProbeMode::Lod2D, bilinear, lookups);
    ASSERT_TRUE(lecture && hardware);
    double worstReference = 0, worstHardware = 0;
    for (size_t i = 0; i < lookups.size(); ++i) {
        const glm::dvec4 expected =
            ref::lectureBilinear(t.levels[0], lookups[i].coord.x, lookups[i].coord.y);
        for (int c = 0; c < 4; ++c) {
            worstReference = std::max(worstReference, std::abs((*lecture)[i][c] - expected[c]));
            worstHardware =
                std::max(worstHardware, double(std::abs((*lecture)[i][c] - (*hardware)[i][c])));
        }
    }
    std::printf(
        "lecture bilinear: max |gpu - reference| %.2f/255, max |lecture - hardware| %.2f/255\n",
        worstReference * 255, worstHardware * 255);
    EXPECT_LE(worstReference, 1.0 / 255.0);
    EXPECT_LE(worstHardware, 4.0 / 255.0);

    std::vector<ProbeLookup> tri =
        randomLookups(256, 8, -1.0f, 2.0f, {0.0f, 0.5f, 1.25f, 2.75f, 4.5f}, false);
    auto lectureTri = probe_->run(ProbeMode::LectureTrilinear, ProbeSampler{}, tri);
    ASSERT_TRUE(lectureTri);
    double worstTri = 0;
    for (size_t i = 0; i < tri.size(); ++i) {
        const glm::dvec4 expected =
            ref::lectureTrilinear(t, tri[i].coord.x, tri[i].coord.y, tri[i].coord.w);
        for (int c = 0; c < 4; ++c) {
            const double e = std::abs((*lectureTri)[i][c] - expected[c]);
            if (e > 1.0 / 255.0 && worstTri <= 1.0 / 255.0)
                std::printf(
                    "trilinear mismatch at (%g, %g) lod %g channel %d: gpu %g reference %g\n",
                    tri[i].coord.x, tri[i].coord.y, tri[i].coord.w, c, (*lectureTri)[i][c],
                    expected[c]);
            worstTri = std::max(worstTri, e);
        }
    }
    EXPECT_LE(worstTri, 1.0 / 255.0);
}

TEST_F(TextureLookups, AnisotropyWithANearestFilterIsRefused) {
    (void)upload(ImageKind::Image2D, 4, 4, 1, false, 1);
    ProbeSampler s;
    s.magFilter = VK_FILTER_NEAREST;
    s.anisotropy = 4.0f;
    auto r = probe_->run(ProbeMode::Lod2D, s, {ProbeLookup{}});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("linear"), std::string::npos);
}

}  // namespace
}  // namespace texmap
namespace texmap {
namespace {

// Lookups in one dispatch at different levels (the lecture's path reaches each level through a
// uniform loop, because lavapipe's texelFetch with per-lane levels returned 0 here).
TEST_F(TextureLookups, LectureLevelsMayDifferPerLookup) {
    const ref::Texture t = upload(ImageKind::Image2D, 31, 55, 1, true, 77);
    std::vector<ProbeLookup> lookups(12);
    for (int i = 0; i < 12; ++i)
        lookups[i].coord = glm::vec4(0.13f + 0.05f * i, 0.61f, 0.0f, float(i % 6));
    auto r = probe_->run(ProbeMode::LectureBilinear, ProbeSampler{}, lookups);
    ASSERT_TRUE(r) << r.error().message;
    for (int i = 0; i < 12; ++i) {
        const glm::dvec4 e =
            ref::lectureBilinear(t.levels[size_t(i % 6)], lookups[i].coord.x, lookups[i].coord.y);
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR((*r)[i][c], e[c], 1.0 / 255.0) << "lookup " << i << " level " << i % 6;
    }
}

}  // namespace
}  // namespace texmap
