// Unit tests of the CTS-style lookup verifier: exact results pass, results off by more than the
// threshold fail, and exactly the ambiguities the device's precision allows are accepted.
#include "lookup_verifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace texmap::reference {
namespace {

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

TextureLevel randomLevel(int w, int h, int d, uint64_t seed) {
    TextureLevel l;
    l.width = w;
    l.height = h;
    l.depth = d;
    Rng rng{seed};
    l.texels.resize(size_t(w) * h * d);
    for (auto& v : l.texels) v = glm::dvec4(rng.uniform(), rng.uniform(), rng.uniform(), 1.0);
    return l;
}

// Two texels along x: 0 and 1 (maximal contrast).
Texture blackWhite() {
    TextureLevel l;
    l.width = 2;
    l.height = 1;
    l.texels = {glm::dvec4(0.0), glm::dvec4(1.0)};
    Texture t;
    t.levels.push_back(l);
    return t;
}

// Levels of one colour each: level L holds L / 8 in every channel.
Texture constantLevels(int size) {
    Texture t;
    for (int l = 0, n = size; n >= 1; ++l, n /= 2) {
        TextureLevel lv;
        lv.width = lv.height = n;
        lv.texels.assign(size_t(n) * n, glm::dvec4(l / 8.0));
        t.levels.push_back(lv);
    }
    return t;
}

SamplerState sampler(Filter f, Wrap w, MipmapMode m) {
    SamplerState s;
    s.magFilter = s.minFilter = f;
    s.mipmapMode = m;
    s.wrapU = s.wrapV = s.wrapW = w;
    return s;
}

TEST(LookupVerifier, ExactResultsPass) {
    const LookupPrecision p;
    Rng rng{1};
    const Texture t2 = makeMipChain(randomLevel(13, 7, 1, 2), Texture::Kind::Image2D);
    const Texture t3 = makeMipChain(randomLevel(5, 6, 3, 3), Texture::Kind::Image3D);
    const Texture tc = makeMipChain(randomLevel(6, 6, 6, 4), Texture::Kind::Cube);
    for (const Texture* t : {&t2, &t3, &tc})
        for (Filter f : {Filter::Nearest, Filter::Linear})
            for (MipmapMode m : {MipmapMode::None, MipmapMode::Nearest, MipmapMode::Linear})
                for (Wrap w : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge,
                               Wrap::ClampToBorder, Wrap::MirrorClampToEdge})
                    for (int n = 0; n < 20; ++n) {
                        const SamplerState s = sampler(f, w, m);
                        const glm::dvec3 c(rng.uniform() * 3 - 1, rng.uniform() * 3 - 1,
                                           rng.uniform() * 3 - 1);
                        const double lambda = rng.uniform() * 4 - 1;
                        const glm::dvec4 r = sampleLod(*t, s, c, lambda);
                        const Verdict v = verifyLookup(*t, s, c, {lambda, lambda}, r, p);
                        EXPECT_TRUE(v.legal) << int(t->kind) << " " << int(f) << " " << int(m)
                                             << " " << int(w) << " distance " << v.distance;
                        EXPECT_LE(v.distance, 1e-12);  // rounding of the blend only
                    }
}

TEST(LookupVerifier, OffByTwiceTheThresholdFails) {
    const LookupPrecision p;
    const Texture t = makeMipChain(randomLevel(8, 8, 1, 9), Texture::Kind::Image2D);
    for (Filter f : {Filter::Nearest, Filter::Linear}) {
        const SamplerState s = sampler(f, Wrap::Repeat, MipmapMode::None);
        // Nearest at a texel centre; linear on the same point (alpha = 0: no weight ambiguity
        // beyond 2^-8 of the neighbour's difference, far below 2 thresholds).
        const glm::dvec3 c(3.5 / 8, 5.5 / 8, 0);
        const glm::dvec4 r = sampleLod(t, s, c, 0.0);
        for (int ch = 0; ch < 4; ++ch) {
            glm::dvec4 off = r;
            off[ch] += 2.0 * p.colorThreshold[ch];
            const Verdict v = verifyLookup(t, s, c, {0.0, 0.0}, off, p);
            EXPECT_FALSE(v.legal) << int(f) << " channel " << ch;
            EXPECT_GT(v.distance, p.colorThreshold[ch]);
            off[ch] = r[ch] + 0.9 * p.colorThreshold[ch];
            EXPECT_TRUE(verifyLookup(t, s, c, {0.0, 0.0}, off, p).legal);
        }
    }
    glm::dvec4 nan(0.0);
    nan.y = std::nan("");
    EXPECT_FALSE(verifyLookup(t, sampler(Filter::Linear, Wrap::Repeat, MipmapMode::None),
                              {0.5, 0.5, 0}, {0, 0}, nan, p)
                     .legal);
}

TEST(LookupVerifier, NearestOnATexelBoundaryAcceptsBothTexels) {
    const Texture t = blackWhite();
    const SamplerState s = sampler(Filter::Nearest, Wrap::ClampToEdge, MipmapMode::None);
    const LookupPrecision p;
    // s = 0.5: u = 1 exactly, between texel 0 and texel 1.
    EXPECT_TRUE(verifyLookup(t, s, {0.5, 0.5, 0}, {0, 0}, glm::dvec4(0.0), p).legal);
    EXPECT_TRUE(verifyLookup(t, s, {0.5, 0.5, 0}, {0, 0}, glm::dvec4(1.0), p).legal);
    EXPECT_FALSE(verifyLookup(t, s, {0.5, 0.5, 0}, {0, 0}, glm::dvec4(0.5), p).legal);
    // A quarter texel away only the nearer texel is legal.
    EXPECT_FALSE(verifyLookup(t, s, {0.375, 0.5, 0}, {0, 0}, glm::dvec4(1.0), p).legal);
    EXPECT_TRUE(verifyLookup(t, s, {0.375, 0.5, 0}, {0, 0}, glm::dvec4(0.0), p).legal);
}

// Linear filtering with the weight alpha quantised to `bits` fraction bits (rounded).
double quantisedLinear(double alpha, int bits) {
    const double scale = std::ldexp(1.0, bits);
    return std::round(alpha * scale) / scale;  // on texels 0 and 1 the result is alpha itself
}

TEST(LookupVerifier, SubTexelQuantisation) {
    const Texture t = blackWhite();
    const SamplerState s = sampler(Filter::Linear, Wrap::ClampToEdge, MipmapMode::None);
    LookupPrecision exact;  // no colour tolerance: only the sub-texel allowance
    exact.colorThreshold = glm::dvec4(1e-9);
    Rng rng{12};
    for (int n = 0; n < 200; ++n) {
        const double alpha = rng.uniform();
        const glm::dvec3 c((0.5 + alpha) / 2.0, 0.5, 0);  // u - 0.5 = alpha
        const double q8 = quantisedLinear(alpha, 8);
        EXPECT_TRUE(verifyLookup(t, s, c, {0, 0}, glm::dvec4(q8), exact).legal) << alpha;
        const double trunc8 = std::floor(alpha * 256.0) / 256.0;  // truncation: error < 2^-8
        EXPECT_TRUE(verifyLookup(t, s, c, {0, 0}, glm::dvec4(trunc8), exact).legal) << alpha;
    }
    // Quantised to 2 bits, alpha = 0.37 becomes 0.25 (error 0.12 > 1/8 - 2^-8): fails even with
    // the default filtered threshold of 4/255.
    LookupPrecision p;
    p.colorThreshold = glm::dvec4(4.0 / 255.0);
    const double alpha = 0.37;
    const glm::dvec3 c((0.5 + alpha) / 2.0, 0.5, 0);
    EXPECT_TRUE(verifyLookup(t, s, c, {0, 0}, glm::dvec4(quantisedLinear(alpha, 8)), p).legal);
    const Verdict v = verifyLookup(t, s, c, {0, 0}, glm::dvec4(quantisedLinear(alpha, 2)), p);
    EXPECT_FALSE(v.legal);
    EXPECT_NEAR(v.distance, 0.12 - std::ldexp(1.0, -8), 1e-6);
}

TEST(LookupVerifier, MipNearestStraddlingAcceptsBothLevels) {
    const Texture t = constantLevels(16);  // level L = L / 8
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Nearest);
    const LookupPrecision p;
    const glm::dvec3 c(0.3, 0.7, 0);
    const auto legal = [&](std::pair<double, double> range, int level) {
        return verifyLookup(t, s, c, range, glm::dvec4(level / 8.0), p).legal;
    };
    EXPECT_TRUE(legal({0.45, 0.55}, 0));
    EXPECT_TRUE(legal({0.45, 0.55}, 1));
    EXPECT_FALSE(legal({0.45, 0.55}, 2));
    EXPECT_TRUE(legal({0.3, 0.4}, 0));
    EXPECT_FALSE(legal({0.3, 0.4}, 1));
    EXPECT_TRUE(legal({1.45, 1.55}, 1));
    EXPECT_TRUE(legal({1.45, 1.55}, 2));
    EXPECT_FALSE(legal({1.45, 1.55}, 0));
    // Exactly lambda = 0.5: preferred ceil(1.0) - 1 = 0, alternative floor(1.0) = 1: both legal.
    EXPECT_TRUE(legal({0.5, 0.5}, 0));
    EXPECT_TRUE(legal({0.5, 0.5}, 1));
    // widenLodRange adds 2^-mipmapBits: 0.45 + [-1/16, 1/16] still reaches only level 0.
    EXPECT_FALSE(legal(widenLodRange({0.4, 0.4}, p), 1));
    EXPECT_TRUE(legal(widenLodRange({0.45, 0.45}, p), 1));
    // Beyond the last level the last level is taken; below 0 (magnified) level 0.
    EXPECT_TRUE(legal({7.0, 9.0}, 4));
    EXPECT_TRUE(legal({-3.0, -1.0}, 0));
    EXPECT_FALSE(legal({-3.0, -1.0}, 1));
}

TEST(LookupVerifier, MipLinearBlendRange) {
    const Texture t = constantLevels(16);
    const SamplerState s = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Linear);
    LookupPrecision p;
    p.colorThreshold = glm::dvec4(1e-9);
    const glm::dvec3 c(0.3, 0.7, 0);
    const auto legal = [&](std::pair<double, double> range, double lambda) {
        return verifyLookup(t, s, c, range, glm::dvec4(lambda / 8.0), p).legal;
    };
    EXPECT_TRUE(legal({1.2, 1.3}, 1.2));
    EXPECT_TRUE(legal({1.2, 1.3}, 1.25));
    EXPECT_TRUE(legal({1.2, 1.3}, 1.3));
    EXPECT_FALSE(legal({1.2, 1.3}, 1.35));
    EXPECT_FALSE(legal({1.2, 1.3}, 1.15));
    EXPECT_TRUE(legal({0.9, 2.1}, 2.05));  // across a level boundary
    EXPECT_FALSE(legal({0.9, 2.1}, 2.15));
    // The sampler's clamp: minLod = 1 makes lambda 0.5 behave as 1.
    SamplerState sc = s;
    sc.minLod = 1.0;
    EXPECT_TRUE(verifyLookup(t, sc, c, {0.5, 0.5}, glm::dvec4(1 / 8.0), p).legal);
    EXPECT_FALSE(verifyLookup(t, sc, c, {0.5, 0.5}, glm::dvec4(0.5 / 8.0), p).legal);
}

TEST(LookupVerifier, MagMinBoundaryAcceptsBothFilters) {
    // A range across lambda = 0 allows magFilter (nearest) and minFilter (linear) on level 0.
    const Texture t = blackWhite();
    SamplerState s = sampler(Filter::Linear, Wrap::ClampToEdge, MipmapMode::None);
    s.magFilter = Filter::Nearest;
    LookupPrecision p;
    p.colorThreshold = glm::dvec4(1e-9);
    const glm::dvec3 c(0.5, 0.5, 0);  // linear: 0.5; nearest: 0 or 1
    EXPECT_TRUE(verifyLookup(t, s, c, {-0.1, 0.1}, glm::dvec4(0.5), p).legal);
    EXPECT_TRUE(verifyLookup(t, s, c, {-0.1, 0.1}, glm::dvec4(1.0), p).legal);
    EXPECT_FALSE(verifyLookup(t, s, c, {-0.1, 0.0}, glm::dvec4(0.5), p).legal);
    EXPECT_FALSE(verifyLookup(t, s, c, {0.05, 0.1}, glm::dvec4(1.0), p).legal);
}

TEST(LookupVerifier, CubeTieAcceptsBothFaces) {
    TextureLevel l;
    l.width = l.height = 4;
    l.depth = 6;
    for (int f = 0; f < 6; ++f)
        for (int n = 0; n < 16; ++n) l.texels.push_back(glm::dvec4(f / 8.0));
    Texture t;
    t.kind = Texture::Kind::Cube;
    t.levels.push_back(l);
    const SamplerState s = sampler(Filter::Nearest, Wrap::Repeat, MipmapMode::None);
    const LookupPrecision p;
    // |x| = |z|: +Z by the recommended rule, but +X is legal within the coordinate's error.
    const glm::dvec3 tie(1.0, 0.3, 1.0);
    EXPECT_TRUE(verifyLookup(t, s, tie, {0, 0}, glm::dvec4(4 / 8.0), p).legal);
    EXPECT_TRUE(verifyLookup(t, s, tie, {0, 0}, glm::dvec4(0 / 8.0), p).legal);
    EXPECT_FALSE(verifyLookup(t, s, tie, {0, 0}, glm::dvec4(2 / 8.0), p).legal);
    // Clearly inside +Z only +Z is legal.
    const glm::dvec3 inside(0.5, 0.3, 1.0);
    EXPECT_TRUE(verifyLookup(t, s, inside, {0, 0}, glm::dvec4(4 / 8.0), p).legal);
    EXPECT_FALSE(verifyLookup(t, s, inside, {0, 0}, glm::dvec4(0 / 8.0), p).legal);
}

TEST(LookupVerifier, CoordinatesWithLittlePrecision) {
    const Texture t = makeMipChain(randomLevel(8, 8, 1, 5), Texture::Kind::Image2D);
    const SamplerState s = sampler(Filter::Nearest, Wrap::Repeat, MipmapMode::None);
    LookupPrecision p;
    p.colorThreshold = glm::dvec4(1e-9);
    const TextureLevel& l = t.levels[0];
    // |s| in [2^20, 2^21) with 20 coordinate bits: an error of 1, i.e. 8 texels either way on
    // an 8-texel repeat: every column is legal. t = 0.5 lies on the boundary of rows 3 and 4
    // (v = 4 exactly), so those rows are legal and no other.
    const glm::dvec3 c(1048576.3, 0.5, 0);
    for (int i = 0; i < 8; ++i) {
        EXPECT_TRUE(verifyLookup(t, s, c, {0, 0}, l.at(i, 3), p).legal) << i;
        EXPECT_TRUE(verifyLookup(t, s, c, {0, 0}, l.at(i, 4), p).legal) << i;
        EXPECT_FALSE(verifyLookup(t, s, c, {0, 0}, l.at(i, 0), p).legal) << i;
    }
    // |s| = 2^22 + 0.3: an error of 4 = 32 texels, more than 32 candidates on an axis: the
    // whole level's hull is legal (every texel), and nothing outside it.
    const glm::dvec3 far(4194304.3, 0.5, 0);
    for (const glm::dvec4& texel : l.texels)
        EXPECT_TRUE(verifyLookup(t, s, far, {0, 0}, texel, p).legal);
    EXPECT_FALSE(verifyLookup(t, s, far, {0, 0}, glm::dvec4(2.0), p).legal);
}

TEST(LookupVerifier, WrongModeOrLevelFails) {
    // The verifier discriminates: a lookup made with another wrap mode, filter or level fails.
    TextureLevel l;
    l.width = 4;
    l.height = 1;
    l.texels = {glm::dvec4(1.0), glm::dvec4(0.0), glm::dvec4(0.0), glm::dvec4(0.0)};
    Texture t;
    t.levels.push_back(l);
    const LookupPrecision p;
    const SamplerState repeat = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::None);
    const SamplerState clamp = sampler(Filter::Linear, Wrap::ClampToEdge, MipmapMode::None);
    const glm::dvec3 c(0.0, 0.5, 0);  // repeat: (t0 + t3) / 2 = 0.5; clamp: t0 = 1
    EXPECT_TRUE(verifyLookup(t, repeat, c, {0, 0}, sampleLod(t, repeat, c, 0), p).legal);
    EXPECT_FALSE(verifyLookup(t, repeat, c, {0, 0}, sampleLod(t, clamp, c, 0), p).legal);
    const SamplerState nearest = sampler(Filter::Nearest, Wrap::Repeat, MipmapMode::None);
    const glm::dvec3 c2(0.2, 0.5, 0);  // u = 0.8: linear 0.3 * t0 + ... vs nearest t0
    EXPECT_FALSE(verifyLookup(t, repeat, c2, {0, 0}, sampleLod(t, nearest, c2, 0), p).legal);
    // Trilinear from the wrong level pair.
    const Texture chain = makeMipChain(randomLevel(16, 16, 1, 8), Texture::Kind::Image2D);
    const SamplerState tri = sampler(Filter::Linear, Wrap::Repeat, MipmapMode::Linear);
    const glm::dvec3 c3(0.33, 0.71, 0);
    EXPECT_TRUE(verifyLookup(chain, tri, c3, {0.5, 0.5}, sampleLod(chain, tri, c3, 0.5), p).legal);
    EXPECT_FALSE(verifyLookup(chain, tri, c3, {0.5, 0.5}, sampleLod(chain, tri, c3, 2.5), p).legal);
}

TEST(LookupVerifier, CoordinateError) {
    EXPECT_EQ(coordinateError(0.0, 20), 0.0);
    EXPECT_EQ(coordinateError(1.0, 20), std::ldexp(1.0, -20));
    EXPECT_EQ(coordinateError(0.75, 20), std::ldexp(1.0, -21));
    EXPECT_EQ(coordinateError(-3.0, 10), std::ldexp(1.0, -9));
}

}  // namespace
}  // namespace texmap::reference
