// Unit tests of the CPU texture sampler against hand tables and analytic values from the Vulkan
// spec's formulas (chapters/textures.adoc). Tolerances: 0 where the arithmetic is exact in
// double (dyadic coordinates and weights), else 1e-12 (a few roundings of values <= ~1000).
#include "sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace texmap::reference {
namespace {

constexpr double kEps = 1e-12;

// A deterministic generator (SplitMix64) for test data.
struct Rng {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
};

TextureLevel makeLevel(int w, int h, int d = 1) {
    TextureLevel l;
    l.width = w;
    l.height = h;
    l.depth = d;
    l.texels.assign(size_t(w) * h * d, glm::dvec4(0.0));
    return l;
}

// Texel (i, j, k) = (i, j, k, 1): a linear function of the texel centre, which linear filtering
// reproduces exactly between centres (alpha-weighted means of i and i + 1).
TextureLevel rampLevel(int w, int h, int d = 1) {
    TextureLevel l = makeLevel(w, h, d);
    for (int k = 0; k < d; ++k)
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) l.at(i, j, k) = glm::dvec4(i, j, k, 1.0);
    return l;
}

TextureLevel randomLevel(int w, int h, int d, uint64_t seed) {
    TextureLevel l = makeLevel(w, h, d);
    Rng rng{seed};
    for (auto& v : l.texels) v = glm::dvec4(rng.uniform(), rng.uniform(), rng.uniform(), 1.0);
    return l;
}

Texture single(TextureLevel l, Texture::Kind kind = Texture::Kind::Image2D) {
    Texture t;
    t.kind = kind;
    t.levels.push_back(std::move(l));
    return t;
}

SamplerState sampler(Filter f, Wrap w, MipmapMode m = MipmapMode::None) {
    SamplerState s;
    s.magFilter = s.minFilter = f;
    s.mipmapMode = m;
    s.wrapU = s.wrapV = s.wrapW = w;
    return s;
}

void expectNear(glm::dvec4 a, glm::dvec4 b, double tol, const char* what) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " channel " << c;
}

// ---- Wrapping Operation -------------------------------------------------------------------

// Hand tables, written from the patterns the spec's table describes (repeat: period n,
// 0..n-1; mirrored repeat: period 2n, 0..n-1 then n-1..0; clamp to edge; clamp to border: -1 and
// n are the border; mirror clamp to edge: mirrored once about -0.5, then clamped) and spot-checked
// against the spec's formulas by hand.
TEST(SamplerWrap, HandTables) {
    const int idx[] = {-9, -8, -5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 6, 7, 8, 14};
    struct Row {
        int size;
        int repeat[16], mirrored[16], clamp[16], border[16], mirrorClamp[16];
    };
    const Row rows[] = {
        {1,
         {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
         {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
         {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
         {-1, -1, -1, -1, -1, -1, -1, 0, 1, 1, 1, 1, 1, 1, 1, 1},
         {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},
        {3,
         {0, 1, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 0, 1, 2, 2},
         {2, 1, 1, 2, 2, 1, 0, 0, 1, 2, 2, 1, 0, 1, 2, 2},
         {0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 2, 2, 2},
         {-1, -1, -1, -1, -1, -1, -1, 0, 1, 2, 3, 3, 3, 3, 3, 3},
         {2, 2, 2, 2, 2, 1, 0, 0, 1, 2, 2, 2, 2, 2, 2, 2}},
        {4,
         {3, 0, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 2, 3, 0, 2},
         {0, 0, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 1, 0, 0, 1},
         {0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3},
         {-1, -1, -1, -1, -1, -1, -1, 0, 1, 2, 3, 4, 4, 4, 4, 4},
         {3, 3, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3}},
        {7,
         {5, 6, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 6, 0, 1, 0},
         {5, 6, 4, 3, 2, 1, 0, 0, 1, 2, 3, 4, 6, 6, 5, 0},
         {0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 6, 6, 6, 6},
         {-1, -1, -1, -1, -1, -1, -1, 0, 1, 2, 3, 4, 6, 7, 7, 7},
         {6, 6, 4, 3, 2, 1, 0, 0, 1, 2, 3, 4, 6, 6, 6, 6}},
    };
    for (const Row& r : rows)
        for (int n = 0; n < 16; ++n) {
            const int i = idx[n];
            EXPECT_EQ(wrapIndex(Wrap::Repeat, i, r.size), r.repeat[n]) << r.size << " " << i;
            EXPECT_EQ(wrapIndex(Wrap::MirroredRepeat, i, r.size), r.mirrored[n])
                << r.size << " " << i;
            EXPECT_EQ(wrapIndex(Wrap::ClampToEdge, i, r.size), r.clamp[n]) << r.size << " " << i;
            EXPECT_EQ(wrapIndex(Wrap::ClampToBorder, i, r.size), r.border[n]) << r.size << " " << i;
            EXPECT_EQ(wrapIndex(Wrap::MirrorClampToEdge, i, r.size), r.mirrorClamp[n])
                << r.size << " " << i;
        }
}

TEST(SamplerWrap, BorderTexelsTakeTheBorderColour) {
    TextureLevel l = makeLevel(2, 1);
    l.at(0, 0) = glm::dvec4(1.0);
    l.at(1, 0) = glm::dvec4(1.0);
    SamplerState s = sampler(Filter::Linear, Wrap::ClampToBorder);
    s.border = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    const Texture t = single(l);
    // s = 0: u - 0.5 = -0.5, i0 = -1 (border), alpha = 0.5; v at the centre of the only row.
    expectNear(sampleLod(t, s, {0.0, 0.5, 0.0}, 0.0), glm::dvec4(0.5, 0.5, 0.5, 1.0), 0.0,
               "half border");
    expectNear(sampleLod(t, s, {2.0, 0.5, 0.0}, 0.0), s.border, 0.0, "all border");
    s = sampler(Filter::Nearest, Wrap::ClampToBorder);
    expectNear(sampleLod(t, s, {-0.01, 0.5, 0.0}, 0.0), s.border, 0.0, "nearest border");
}

// ---- Texel centres and nearest ------------------------------------------------------------

TEST(SamplerCentres, LinearTexelCentres) {
    TextureLevel l = makeLevel(2, 1);
    l.at(0, 0) = glm::dvec4(0.0);
    l.at(1, 0) = glm::dvec4(1.0);
    const Texture t = single(l);
    const SamplerState clamp = sampler(Filter::Linear, Wrap::ClampToEdge);
    EXPECT_EQ(sampleLod(t, clamp, {0.25, 0.5, 0}, 0.0).x, 0.0);
    EXPECT_EQ(sampleLod(t, clamp, {0.5, 0.5, 0}, 0.0).x, 0.5);
    EXPECT_EQ(sampleLod(t, clamp, {0.75, 0.5, 0}, 0.0).x, 1.0);

    const glm::dvec4 a(1, 0, 0, 1), b(0, 1, 0, 1), c(0, 0, 1, 1), d(0.25, 0.5, 0.75, 1);
    TextureLevel abcd = makeLevel(4, 1);
    abcd.at(0, 0) = a;
    abcd.at(1, 0) = b;
    abcd.at(2, 0) = c;
    abcd.at(3, 0) = d;
    const Texture t4 = single(abcd);
    expectNear(sampleLod(t4, sampler(Filter::Linear, Wrap::Repeat), {0, 0.5, 0}, 0.0),
               (a + d) / 2.0, 0.0, "repeat s=0");
    expectNear(sampleLod(t4, sampler(Filter::Linear, Wrap::ClampToEdge), {0, 0.5, 0}, 0.0), a, 0.0,
               "clamp s=0");
}

TEST(SamplerCentres, NearestExactAtCentresAndWithin0498) {
    const TextureLevel l = randomLevel(7, 5, 1, 7);
    const Texture t = single(l);
    const SamplerState s = sampler(Filter::Nearest, Wrap::Repeat);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 7; ++i)
            for (double du : {0.0, -0.498, 0.498})
                for (double dv : {0.0, -0.498, 0.498}) {
                    const glm::dvec3 c((i + 0.5 + du) / 7.0, (j + 0.5 + dv) / 5.0, 0.0);
                    EXPECT_EQ(sampleLod(t, s, c, 0.0), l.at(i, j)) << i << "," << j;
                }
}

TEST(SamplerCentres, RepeatIsPeriodic) {
    const Texture t = single(randomLevel(7, 5, 1, 11));
    for (Filter f : {Filter::Nearest, Filter::Linear}) {
        const SamplerState s = sampler(f, Wrap::Repeat);
        for (int k = 0; k < 1000; ++k) {
            // Exactly representable: u = -3 + k * 3/1024 (and so is u + 1, and u * 7).
            const double u = -3.0 + k * (3.0 / 1024.0), v = 0.3125;
            const glm::dvec4 a = sampleLod(t, s, {u, v, 0}, 0.0);
            const glm::dvec4 b = sampleLod(t, s, {u + 1.0, v, 0}, 0.0);
            expectNear(a, b, kEps, "tex(u) == tex(u + 1)");
        }
    }
}

// ---- The lecture's formulas ---------------------------------------------------------------

TEST(SamplerLecture, NearestIndexInRangeAndEqualToVulkanRepeat) {
    const double us[] = {1.0, -0.0, std::nextafter(1.0, 0.0), -1e-9, -1e-30, 3.0};
    for (int w : {1, 3, 256}) {
        TextureLevel l = makeLevel(w, 1);
        for (int i = 0; i < w; ++i) l.at(i, 0) = glm::dvec4(i);
        const Texture t = single(l);
        const SamplerState s = sampler(Filter::Nearest, Wrap::Repeat);
        for (double u : us) {
            const int i = lectureNearestIndex(u, w);
            EXPECT_GE(i, 0) << u << " w=" << w;
            EXPECT_LE(i, w - 1) << u << " w=" << w;
            // Vulkan nearest + repeat: floor(u * w) mod w. They agree on all of these (u = 1.0
            // and 3.0 give 0 in both: the lecture's u - floor(u) is the repeat-consistent choice).
            const int vk = int(sampleLod(t, s, {u, 0.5, 0}, 0.0).x);
            EXPECT_EQ(i, vk) << u << " w=" << w;
            EXPECT_EQ(lectureNearest(l, u, 0.5).x, double(vk));
            // The same in float, as GLSL computes it (fract(-1e-9f) rounds to 1.0f).
            const int fi = lectureNearestIndexFloat(float(u), w);
            EXPECT_GE(fi, 0);
            EXPECT_LE(fi, w - 1);
        }
        EXPECT_EQ(lectureNearestIndex(1.0, w), 0);
        EXPECT_EQ(lectureNearestIndex(-1e-30, w), w - 1);
        EXPECT_EQ(lectureNearestIndexFloat(-1e-9f, w), w - 1);
        EXPECT_EQ(lectureNearestIndexFloat(std::nextafter(1.0f, 0.0f), w), w - 1);
    }
}

TEST(SamplerLecture, BilinearIsVulkanLinearRepeat) {
    const TextureLevel l = randomLevel(31, 55, 1, 5);
    const Texture t = single(l);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat);
    Rng rng{99};
    for (int n = 0; n < 500; ++n) {
        const double u = rng.uniform() * 4 - 2, v = rng.uniform() * 4 - 2;
        expectNear(lectureBilinear(l, u, v), sampleLod(t, s, {u, v, 0}, 0.0), 1e-9, "bilinear");
    }
    // Trilinear on a chain: the mip blend of two bilinear lookups.
    const Texture chain = makeMipChain(randomLevel(32, 16, 1, 6), Texture::Kind::Image2D);
    SamplerState st = s;
    st.mipmapMode = MipmapMode::Linear;
    for (double lambda : {0.25, 1.0, 1.75, 3.5, 9.0})
        expectNear(lectureTrilinear(chain, 0.3, 0.7, lambda),
                   sampleLod(chain, st, {0.3, 0.7, 0}, lambda), kEps, "trilinear");
}

// ---- LOD ----------------------------------------------------------------------------------

TEST(SamplerLod, ScaleFactorBiasAndClamp) {
    const Texture t = makeMipChain(randomLevel(64, 64, 1, 3), Texture::Kind::Image2D);
    SamplerState s;
    const double px = 1.0 / 64.0;
    EXPECT_EQ(computeLod(t, s, {2 * px, 0, 0}, {0, 2 * px, 0}), 1.0);  // 2x minification
    EXPECT_EQ(computeLod(t, s, {4 * px, 0, 0}, {0, 1 * px, 0}), 2.0);  // rho_max
    EXPECT_NEAR(computeLod(t, s, {3 * px, 4 * px, 0}, {0, 0, 0}), std::log2(5.0), kEps);  // |m|
    EXPECT_EQ(computeLod(t, s, {0.5 * px, 0, 0}, {0, 0.5 * px, 0}), 0.0);  // -1, clamped by minLod
    s.minLod = -1000.0;
    EXPECT_EQ(computeLod(t, s, {0.5 * px, 0, 0}, {0, 0.5 * px, 0}), -1.0);
    EXPECT_EQ(computeLod(t, s, {0, 0, 0}, {0, 0, 0}), -1000.0);  // log2(0) = -inf -> minLod
    s.lodBias = 0.5;
    EXPECT_EQ(computeLod(t, s, {2 * px, 0, 0}, {0, 2 * px, 0}), 1.5);
    s.lodBias = 100.0;  // clamped to maxSamplerLodBias = 16
    EXPECT_EQ(computeLod(t, s, {2 * px, 0, 0}, {0, 2 * px, 0}), 17.0);
    s.maxLod = 3.25;
    EXPECT_EQ(computeLod(t, s, {2 * px, 0, 0}, {0, 2 * px, 0}), 3.25);
    s.lodBias = -100.0;
    s.minLod = 0.75;
    EXPECT_EQ(computeLod(t, s, {2 * px, 0, 0}, {0, 2 * px, 0}), 0.75);
    // 2D ignores the r derivative; 3D uses it (times the depth).
    SamplerState s0;
    EXPECT_EQ(computeLod(t, s0, {0, 0, 1.0}, {0, 0, 0}), 0.0);
    const Texture t3 = single(randomLevel(4, 4, 8, 1), Texture::Kind::Image3D);
    EXPECT_EQ(computeLod(t3, s0, {0, 0, 0.5}, {0, 0, 0}), 2.0);
}

TEST(SamplerLod, MagnificationUsesMagFilter) {
    const Texture t = makeMipChain(randomLevel(16, 16, 1, 4), Texture::Kind::Image2D);
    SamplerState s;
    s.magFilter = Filter::Nearest;
    s.minFilter = Filter::Linear;
    s.minLod = -10.0;
    const double px = 1.0 / 16.0;
    const glm::dvec3 c(0.37, 0.61, 0.0);
    // lambda = -1: magnified -> nearest on level 0.
    expectNear(sampleGrad(t, s, c, {0.5 * px, 0, 0}, {0, 0.5 * px, 0}),
               sampleLevel(t, s, 0, Filter::Nearest, c), 0.0, "mag");
    // lambda = 0 is still magnification ("lambda <= 0").
    expectNear(sampleLod(t, s, c, 0.0), sampleLevel(t, s, 0, Filter::Nearest, c), 0.0, "lambda 0");
    // lambda = 1: minified -> linear on level 1.
    expectNear(sampleGrad(t, s, c, {2 * px, 0, 0}, {0, 2 * px, 0}),
               sampleLevel(t, s, 1, Filter::Linear, c), 0.0, "min");
}

TEST(SamplerLod, IntervalContainsLodAndIsTightWhenAxisAligned) {
    const Texture t = makeMipChain(randomLevel(64, 32, 1, 3), Texture::Kind::Image2D);
    SamplerState s;
    s.minLod = -100.0;
    Rng rng{17};
    for (int n = 0; n < 1000; ++n) {
        const glm::dvec3 dx(rng.uniform() - 0.5, rng.uniform() - 0.5, 0),
            dy(rng.uniform() - 0.5, rng.uniform() - 0.5, 0);
        const double l = computeLod(t, s, dx * 0.1, dy * 0.1);
        for (RhoBound b : {RhoBound::Spec, RhoBound::Cts}) {
            const auto [lo, hi] = lodInterval(t, s, dx * 0.1, dy * 0.1, b);
            EXPECT_LE(lo, l + kEps);
            EXPECT_GE(hi, l - kEps);
        }
    }
    const glm::dvec3 dx(4.0 / 64, 0, 0), dy(0, 1.0 / 32, 0);  // rho_x = 4, rho_y = 1
    const auto cts = lodInterval(t, s, dx, dy, RhoBound::Cts);
    EXPECT_EQ(cts.first, 2.0);
    EXPECT_EQ(cts.second, 2.0);
    const auto spec = lodInterval(t, s, dx, dy, RhoBound::Spec);
    EXPECT_EQ(spec.first, 2.0);
    EXPECT_NEAR(spec.second, 2.5, kEps);  // log2(sqrt(2) * 4)
    // Diagonal: [max, sum] = [1, 2] texels -> lambda in [0, 1] (Cts); exact length sqrt(2).
    const glm::dvec3 diag(1.0 / 64, 1.0 / 32, 0);
    const auto dc = lodInterval(t, s, diag, glm::dvec3(0), RhoBound::Cts);
    EXPECT_NEAR(dc.first, 0.0, kEps);
    EXPECT_NEAR(dc.second, 1.0, kEps);
    EXPECT_NEAR(computeLod(t, s, diag, glm::dvec3(0)), 0.5, kEps);
}

// ---- Mip selection ------------------------------------------------------------------------

// Levels of a single colour each: level L has the value L in every channel.
Texture constantLevels(int size, Texture::Kind kind = Texture::Kind::Image2D) {
    Texture t;
    t.kind = kind;
    for (int l = 0, n = size; n >= 1; ++l, n /= 2) {
        TextureLevel lv = makeLevel(n, n, kind == Texture::Kind::Cube ? 6 : 1);
        for (auto& v : lv.texels) v = glm::dvec4(l);
        t.levels.push_back(lv);
    }
    return t;
}

TEST(SamplerMip, NearestAndLinearSelection) {
    const Texture t = constantLevels(16);  // levels 0..4
    const glm::dvec3 c(0.3, 0.6, 0);
    SamplerState s = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Nearest);
    // nearest(d') = ceil(d' + 0.5) - 1 (the spec's preferred rule: .5 rounds down).
    const std::pair<double, double> nearest[] = {{-2.0, 0}, {0.0, 0},  {0.5, 0},
                                                 {0.51, 1}, {1.25, 1}, {1.5, 1},
                                                 {1.6, 2},  {3.9, 4},  {7.0, 4}};
    for (auto [lambda, level] : nearest)
        EXPECT_EQ(sampleLod(t, s, c, lambda).x, level) << "lambda " << lambda;
    s.mipmapMode = MipmapMode::Linear;
    const std::pair<double, double> linear[] = {{-1.0, 0.0},  {0.5, 0.5}, {1.25, 1.25},
                                                {3.75, 3.75}, {4.0, 4.0}, {6.0, 4.0}};
    for (auto [lambda, value] : linear)
        EXPECT_NEAR(sampleLod(t, s, c, lambda).x, value, kEps) << "lambda " << lambda;
    s.mipmapMode = MipmapMode::None;
    EXPECT_EQ(sampleLod(t, s, c, 2.5).x, 0.0);
}

TEST(SamplerMip, TrilinearBlend) {
    const Texture t = makeMipChain(randomLevel(32, 32, 1, 21), Texture::Kind::Image2D);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Linear);
    const glm::dvec3 c(0.41, 0.13, 0);
    for (double lambda : {0.25, 1.3, 2.75}) {
        const int d = int(std::floor(lambda));
        const double f = lambda - d;
        const glm::dvec4 expected = (1 - f) * sampleLevel(t, s, d, Filter::Linear, c) +
                                    f * sampleLevel(t, s, d + 1, Filter::Linear, c);
        expectNear(sampleLod(t, s, c, lambda), expected, kEps, "trilinear");
    }
}

TEST(SamplerMip, BoxChain) {
    // Even sizes: the 2x2 mean; odd: area weights; a constant stays constant; sizes halve.
    TextureLevel l = makeLevel(4, 2);
    for (int i = 0; i < 4; ++i) {
        l.at(i, 0) = glm::dvec4(i);
        l.at(i, 1) = glm::dvec4(i + 4);
    }
    const Texture t = makeMipChain(l, Texture::Kind::Image2D);
    ASSERT_EQ(t.levels.size(), 3u);
    EXPECT_EQ(t.levels[1].width, 2);
    EXPECT_EQ(t.levels[1].height, 1);
    EXPECT_EQ(t.levels[1].at(0, 0).x, (0 + 1 + 4 + 5) / 4.0);
    EXPECT_EQ(t.levels[1].at(1, 0).x, (2 + 3 + 6 + 7) / 4.0);
    EXPECT_EQ(t.levels[2].at(0, 0).x, 3.5);
    TextureLevel odd = makeLevel(3, 1);
    odd.at(0, 0) = glm::dvec4(0);
    odd.at(1, 0) = glm::dvec4(3);
    odd.at(2, 0) = glm::dvec4(6);
    const Texture to = makeMipChain(odd, Texture::Kind::Image2D);
    ASSERT_EQ(to.levels.size(), 2u);
    EXPECT_NEAR(to.levels[1].at(0, 0).x, 3.0, kEps);  // 3 -> 1 covers all three equally
    TextureLevel c = makeLevel(5, 7, 3);
    for (auto& v : c.texels) v = glm::dvec4(0.25);
    const Texture t3 = makeMipChain(c, Texture::Kind::Image3D);
    ASSERT_EQ(t3.levels.size(), 3u);  // 5x7x3 -> 2x3x1 -> 1x1x1
    EXPECT_EQ(t3.levels[1].depth, 1);
    for (const auto& lv : t3.levels)
        for (const auto& v : lv.texels) EXPECT_NEAR(v.x, 0.25, kEps);
    const Texture cube = constantLevels(8, Texture::Kind::Cube);
    const Texture cubeChain = makeMipChain(cube.levels[0], Texture::Kind::Cube);
    ASSERT_EQ(cubeChain.levels.size(), 4u);
    EXPECT_EQ(cubeChain.levels[3].depth, 6);
}

// ---- 3D and non-power-of-two sizes --------------------------------------------------------

TEST(SamplerSizes, Trilinear3DAgainstDirectFormula) {
    const TextureLevel l = randomLevel(3, 7, 5, 31);
    const Texture t = single(l, Texture::Kind::Image3D);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat);
    Rng rng{5};
    for (int n = 0; n < 300; ++n) {
        const glm::dvec3 c(rng.uniform() * 3 - 1, rng.uniform() * 3 - 1, rng.uniform() * 3 - 1);
        // The spec's tau_3D = sum over i0..i1, j0..j1, k0..k1 of w_i w_j w_k tau_ijk.
        const double x = c.x * 3 - 0.5, y = c.y * 7 - 0.5, z = c.z * 5 - 0.5;
        const int i0 = int(std::floor(x)), j0 = int(std::floor(y)), k0 = int(std::floor(z));
        const double wi[2] = {1 - (x - i0), x - i0}, wj[2] = {1 - (y - j0), y - j0},
                     wk[2] = {1 - (z - k0), z - k0};
        glm::dvec4 expected(0.0);
        for (int dk = 0; dk < 2; ++dk)
            for (int dj = 0; dj < 2; ++dj)
                for (int di = 0; di < 2; ++di) {
                    const int i = ((i0 + di) % 3 + 3) % 3, j = ((j0 + dj) % 7 + 7) % 7,
                              k = ((k0 + dk) % 5 + 5) % 5;
                    expected += wi[di] * wj[dj] * wk[dk] * l.at(i, j, k);
                }
        expectNear(sampleLod(t, s, c, 0.0), expected, kEps, "3D");
    }
    // A linear function of the texel centres is reproduced exactly (clamped region excluded).
    const Texture ramp = single(rampLevel(3, 7, 5), Texture::Kind::Image3D);
    const SamplerState clamp = sampler(Filter::Linear, Wrap::ClampToEdge);
    for (int n = 0; n < 300; ++n) {
        const double u = 0.5 + rng.uniform() * 2, v = 0.5 + rng.uniform() * 6,
                     w = 0.5 + rng.uniform() * 4;
        expectNear(sampleLod(ramp, clamp, {u / 3, v / 7, w / 5}, 0.0),
                   glm::dvec4(u - 0.5, v - 0.5, w - 0.5, 1.0), kEps, "3D ramp");
    }
}

TEST(SamplerSizes, NonPowerOfTwo2D) {
    const int sizes[][2] = {{3, 7}, {31, 55}, {127, 99}, {1, 1}};
    Rng rng{8};
    for (auto [w, h] : sizes) {
        const TextureLevel l = rampLevel(w, h);
        const Texture t = single(l);
        const SamplerState lin = sampler(Filter::Linear, Wrap::ClampToEdge);
        const SamplerState near = sampler(Filter::Nearest, Wrap::ClampToEdge);
        for (int n = 0; n < 200; ++n) {
            const double u = 0.5 + rng.uniform() * (w - 1), v = 0.5 + rng.uniform() * (h - 1);
            expectNear(sampleLod(t, lin, {u / w, v / h, 0}, 0.0),
                       glm::dvec4(u - 0.5, v - 0.5, 0, 1), 1e-9, "ramp");
            expectNear(sampleLod(t, near, {u / w, v / h, 0}, 0.0),
                       glm::dvec4(std::floor(u), std::floor(v), 0, 1), 0.0, "nearest");
        }
    }
    // 1x1: every mode but border gives the texel everywhere.
    const Texture one = single(randomLevel(1, 1, 1, 2));
    for (Wrap m : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::MirrorClampToEdge})
        for (Filter f : {Filter::Nearest, Filter::Linear})
            for (double u : {-2.3, 0.0, 0.5, 0.99, 1.7})
                expectNear(sampleLod(one, sampler(f, m), {u, 1 - u, 0}, 0.0),
                           one.levels[0].texels[0], kEps, "1x1");
}

TEST(SamplerSizes, MirrorModes) {
    TextureLevel l = makeLevel(4, 1);
    for (int i = 0; i < 4; ++i) l.at(i, 0) = glm::dvec4(i);
    const Texture t = single(l);
    // Nearest at the centre of texel index i (u = i + 0.5), through the wrap tables.
    const auto at = [&](Wrap m, int i) {
        return sampleLod(t, sampler(Filter::Nearest, m), {(i + 0.5) / 4, 0.5, 0}, 0.0).x;
    };
    EXPECT_EQ(at(Wrap::MirroredRepeat, 4), 3.0);
    EXPECT_EQ(at(Wrap::MirroredRepeat, -1), 0.0);
    EXPECT_EQ(at(Wrap::MirroredRepeat, 9), 1.0);
    EXPECT_EQ(at(Wrap::MirrorClampToEdge, -2), 1.0);
    EXPECT_EQ(at(Wrap::MirrorClampToEdge, -7), 3.0);
    EXPECT_EQ(at(Wrap::MirrorClampToEdge, 6), 3.0);
    // Linear mirrored repeat at s = 0: texels -1 -> 0 and 0 -> 0: the edge texel.
    EXPECT_EQ(sampleLod(t, sampler(Filter::Linear, Wrap::MirroredRepeat), {0, 0.5, 0}, 0.0).x, 0.0);
}

// ---- Cube maps ----------------------------------------------------------------------------

// Texel (i, j) of face f holds f * 100 + j * 10 + i, so a value names its texel.
Texture namedCube(int n) {
    TextureLevel l = makeLevel(n, n, 6);
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) l.at(i, j, f) = glm::dvec4(f * 100 + j * 10 + i);
    return single(l, Texture::Kind::Cube);
}

TEST(SamplerCube, FaceSelection) {
    const Texture t = constantLevels(4, Texture::Kind::Cube);
    Texture faces = t;
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) faces.levels[0].at(i, j, f) = glm::dvec4(f);
    const SamplerState s = sampler(Filter::Nearest, Wrap::Repeat);
    const std::pair<glm::dvec3, int> cases[] = {
        {{1, 0.2, -0.3}, 0}, {{-1, 0.2, 0.3}, 1}, {{0.1, 1, 0.3}, 2}, {{0.1, -1, 0.3}, 3},
        {{0.1, 0.2, 1}, 4},  {{0.1, 0.2, -1}, 5}, {{1, 1, 1}, 4},     {{-1, -1, -1}, 5},
        {{1, 1, 0}, 2},      {{0, 1, 1}, 4},      {{1, 0, -1}, 5},    {{-1, -1, 0}, 3},
        {{0, 0, 0}, 4},
    };
    for (auto [dir, face] : cases) {
        EXPECT_EQ(cubeFace(dir).face, face) << dir.x << "," << dir.y << "," << dir.z;
        EXPECT_EQ(sampleLod(faces, s, dir, 0.0).x, face);
    }
    // The coordinate table: +X has s_c = -r_z, t_c = -r_y.
    const CubeFaceCoord c = cubeFace({2.0, -1.0, 1.0});
    EXPECT_EQ(c.face, 0);
    EXPECT_EQ(c.s, 0.25);
    EXPECT_EQ(c.t, 0.75);
}

TEST(SamplerCube, EdgeBlendsWithAdjacentFace) {
    const int n = 4;
    const Texture t = namedCube(n);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat);
    // On +Z (s_c = r_x, t_c = -r_y) at s_face = 1, t_face = 0.375 (the centre of row j = 1):
    // u = 4, so i0 = 3 (alpha = 0.5) and i1 = 4 lies on +X, whose s_c = -r_z = -1 (column 0)
    // and t_c = -r_y (row 1). Half of +Z(3, 1) and half of +X(0, 1).
    const glm::dvec3 dir(1.0, 0.25, 1.0);
    EXPECT_EQ(cubeFace(dir).face, 4);
    EXPECT_EQ(sampleLod(t, s, dir, 0.0).x, 0.5 * 413 + 0.5 * 10);
    // The value is continuous across the edge: just on the +X side it is the same blend.
    EXPECT_NEAR(sampleLod(t, s, {1.0, 0.25, 1.0 - 1e-9}, 0.0).x, 0.5 * 413 + 0.5 * 10, 1e-6);
}

TEST(SamplerCube, CornerAveragesThreeTexels) {
    const int n = 4;
    const Texture t = namedCube(n);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat);
    // (1, 1, 1) selects +Z at s_face = 1, t_face = 0: the four taps are +Z(3, 0), the +X texel
    // (0, 0) across the i edge, the +Y texel (3, 3) across the j edge, and the corner texel,
    // which is the mean of those three; so the result is that mean too.
    const double zx = 403, xz = 0, yz = 233;
    EXPECT_NEAR(cubeTexel(t.levels[0], 4, n, -1).x, (zx + xz + yz) / 3.0, kEps);
    EXPECT_NEAR(sampleLod(t, s, {1, 1, 1}, 0.0).x, (zx + xz + yz) / 3.0, kEps);
    // Edge texels one beyond each side of +Z map to the adjacent faces' edge texels.
    EXPECT_EQ(cubeTexel(t.levels[0], 4, n, 1).x, 10.0);    // +X (0, 1)
    EXPECT_EQ(cubeTexel(t.levels[0], 4, -1, 1).x, 113.0);  // -X (3, 1): s_c = +r_z = 1
    EXPECT_EQ(cubeTexel(t.levels[0], 4, 2, -1).x, 232.0);  // +Y (2, 3): t_c = r_z = 1
    EXPECT_EQ(cubeTexel(t.levels[0], 4, 2, n).x, 302.0);   // -Y (2, 0): t_c = -r_z = -1
}

TEST(SamplerCube, SeamlessAcrossAllEdges) {
    // Sampling on either side of any of the 12 edges gives (nearly) the same value.
    const Texture t = single(randomLevel(5, 5, 6, 77), Texture::Kind::Cube);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat);
    Rng rng{3};
    for (int axisA = 0; axisA < 3; ++axisA)
        for (int axisB = axisA + 1; axisB < 3; ++axisB)
            for (double sa : {-1.0, 1.0})
                for (double sb : {-1.0, 1.0})
                    for (int n = 0; n < 20; ++n) {
                        glm::dvec3 d(0.0);
                        const int other = 3 - axisA - axisB;
                        d[other] = rng.uniform() * 1.8 - 0.9;
                        d[axisA] = sa;
                        d[axisB] = sb;
                        glm::dvec3 a = d, b = d;
                        a[axisA] *= 1 + 1e-10;  // face A wins
                        b[axisB] *= 1 + 1e-10;  // face B wins
                        ASSERT_NE(cubeFace(a).face, cubeFace(b).face);
                        expectNear(sampleLod(t, s, a, 0.0), sampleLod(t, s, b, 0.0), 1e-8, "seam");
                    }
}

TEST(SamplerCube, DerivativeTransformation) {
    // On +Z with direction (x, y, 1): s_face = 0.5 x + 0.5, so d s_face / d x = 0.5 and
    // d t_face / d y = -0.5; a change of r_z scales: s_face = 0.5 x / z + 0.5.
    const glm::dvec3 dir(0.2, -0.4, 1.0);
    const glm::dvec3 ds = cubeFaceDerivatives(dir, {1, 0, 0});
    EXPECT_NEAR(ds.x, 0.5, kEps);
    EXPECT_NEAR(ds.y, 0.0, kEps);
    const glm::dvec3 dt = cubeFaceDerivatives(dir, {0, 1, 0});
    EXPECT_NEAR(dt.y, -0.5, kEps);
    const glm::dvec3 dz = cubeFaceDerivatives(dir, {0, 0, 1});
    EXPECT_NEAR(dz.x, -0.5 * 0.2, kEps);
    EXPECT_NEAR(dz.y, -0.5 * 0.4, kEps);  // t_face = -0.5 y / z + 0.5
    // Negative major axis: -Z with s_c = -r_x: d s_face / d x = -0.5 / |z|.
    const glm::dvec3 dn = cubeFaceDerivatives({0.1, 0.1, -2.0}, {1, 0, 0});
    EXPECT_NEAR(dn.x, -0.25, kEps);
    // sampleGrad on a cube: face-space scale of 2 texels per pixel -> lambda = 1.
    const Texture cube = constantLevels(16, Texture::Kind::Cube);
    SamplerState s = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Linear);
    EXPECT_NEAR(sampleGrad(cube, s, {0.0, 0.0, 1.0}, {4.0 / 16, 0, 0}, {0, 4.0 / 16, 0}).x, 1.0,
                kEps);
}

}  // namespace
}  // namespace texmap::reference
