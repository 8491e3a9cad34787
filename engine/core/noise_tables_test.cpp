// Unit tests of the noise tables: the documented procedure, determinism and the phi / Gamma lookup.
#include "core/noise_tables.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace texmap {
namespace {

// The published first outputs of SplitMix64 with seed 0 (e.g. Vigna's splitmix64.c test vector).
TEST(NoiseTables, SplitMix64KnownOutputs) {
    SplitMix64 rng(0);
    EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafull);
    EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ull);
    EXPECT_EQ(rng.next(), 0x06c45d188009454full);
    SplitMix64 u(7);
    for (int n = 0; n < 1000; ++n) {
        const double x = u.nextDouble();
        ASSERT_GE(x, 0.0);
        ASSERT_LT(x, 1.0);
    }
}

// Golden values from an independent Python port of the header's procedure (exact fma through
// fractions.Fraction, Python floats for the rest); they pin the procedure that the GPU side and
// the README quote, on every platform.
TEST(NoiseTables, GoldenValuesSeed0And1) {
    const NoiseTables t0 = makeNoiseTables(0);
    const std::array<int, 16> p0 = {40,  159, 222, 51,  179, 27,  122, 8,
                                    241, 55,  64,  192, 58,  189, 72,  75};
    for (size_t i = 0; i < p0.size(); ++i) EXPECT_EQ(t0.permutation[i], p0[i]) << i;
    EXPECT_EQ(t0.permutation[252], 211);
    EXPECT_EQ(t0.permutation[255], 138);
    const double tol = 1e-15;
    EXPECT_NEAR(t0.gradients[0].x, -0.65919076842549396, tol);
    EXPECT_NEAR(t0.gradients[0].y, 0.54886030675337827, tol);
    EXPECT_NEAR(t0.gradients[0].z, -0.51402324314489345, tol);
    EXPECT_NEAR(t0.gradients[1].x, 0.11050685058903498, tol);
    EXPECT_NEAR(t0.gradients[1].y, 0.25454020303774433, tol);
    EXPECT_NEAR(t0.gradients[1].z, 0.96072759979631928, tol);
    EXPECT_NEAR(t0.gradients[255].x, -0.78654118377479265, tol);
    EXPECT_NEAR(t0.gradients[255].y, 0.18794088416560661, tol);
    EXPECT_NEAR(t0.gradients[255].z, -0.58824415873444746, tol);

    const NoiseTables t1 = makeNoiseTables(1);
    const std::array<int, 16> p1 = {71,  118, 72, 191, 172, 117, 166, 126,
                                    104, 59,  32, 192, 79,  77,  181, 101};
    for (size_t i = 0; i < p1.size(); ++i) EXPECT_EQ(t1.permutation[i], p1[i]) << i;
    EXPECT_EQ(t1.permutation[255], 156);
    EXPECT_NEAR(t1.gradients[0].x, -0.20274504021579695, tol);
    EXPECT_NEAR(t1.gradients[0].y, -0.20308944041506807, tol);
    EXPECT_NEAR(t1.gradients[0].z, 0.95794004397967913, tol);
    EXPECT_NEAR(t1.gradients[255].x, -0.67127843203114756, tol);
    EXPECT_NEAR(t1.gradients[255].y, 0.61879407401887287, tol);
    EXPECT_NEAR(t1.gradients[255].z, 0.40801857880362474, tol);
}

TEST(NoiseTables, SameSeedGivesIdenticalTables) {
    for (uint64_t seed : {0ull, 1ull, 42ull, 0xffffffffffffffffull}) {
        const NoiseTables a = makeNoiseTables(seed), b = makeNoiseTables(seed);
        EXPECT_EQ(a.seed, seed);
        EXPECT_EQ(a.permutation, b.permutation);
        for (int n = 0; n < NoiseTables::kSize; ++n) {
            // Bitwise identical, not merely close.
            EXPECT_EQ(a.gradients[size_t(n)].x, b.gradients[size_t(n)].x);
            EXPECT_EQ(a.gradients[size_t(n)].y, b.gradients[size_t(n)].y);
            EXPECT_EQ(a.gradients[size_t(n)].z, b.gradients[size_t(n)].z);
        }
    }
}

TEST(NoiseTables, DifferentSeedsGiveDifferentTables) {
    const std::array<uint64_t, 4> seeds = {0, 1, 2, 0xffffffffffffffffull};
    for (size_t a = 0; a < seeds.size(); ++a)
        for (size_t b = a + 1; b < seeds.size(); ++b) {
            const NoiseTables ta = makeNoiseTables(seeds[a]), tb = makeNoiseTables(seeds[b]);
            EXPECT_NE(ta.permutation, tb.permutation) << seeds[a] << " " << seeds[b];
            int sameGradients = 0;
            for (int n = 0; n < NoiseTables::kSize; ++n)
                sameGradients += ta.gradients[size_t(n)] == tb.gradients[size_t(n)];
            EXPECT_EQ(sameGradients, 0) << seeds[a] << " " << seeds[b];
        }
}

TEST(NoiseTables, GradientsAreUnitAndSpreadOut) {
    for (uint64_t seed : {0ull, 1ull, 2ull, 3ull}) {
        const NoiseTables t = makeNoiseTables(seed);
        glm::dvec3 mean(0.0);
        for (const glm::dvec3& g : t.gradients) {
            EXPECT_NEAR(glm::length(g), 1.0, 1e-12);
            mean += g / double(NoiseTables::kSize);
        }
        // Uniform on the sphere: the mean of 256 has a standard deviation of about
        // sqrt(1/3 / 256) = 0.036 per axis; 0.2 only catches a biased sampler.
        EXPECT_LT(glm::length(mean), 0.2) << seed;
    }
}

TEST(NoiseTables, PermutationIsAPermutation) {
    for (uint64_t seed : {0ull, 1ull, 2ull, 3ull, 12345ull}) {
        const NoiseTables t = makeNoiseTables(seed);
        std::array<int, NoiseTables::kSize> sorted = t.permutation;
        std::sort(sorted.begin(), sorted.end());
        for (int i = 0; i < NoiseTables::kSize; ++i) ASSERT_EQ(sorted[size_t(i)], i) << seed;
        // Shuffled, not the identity (fixed points of a random permutation: about 1 on average).
        int fixedPoints = 0;
        for (int i = 0; i < NoiseTables::kSize; ++i) fixedPoints += t.permutation[size_t(i)] == i;
        EXPECT_LT(fixedPoints, 10) << seed;
    }
}

TEST(NoiseTables, PhiUsesTheFloorModulo) {
    const NoiseTables t = makeNoiseTables(0);
    EXPECT_EQ(noisePhi(t, -1), noisePhi(t, 255));
    EXPECT_EQ(noisePhi(t, -256), noisePhi(t, 0));
    EXPECT_EQ(noisePhi(t, -257), noisePhi(t, 255));
    EXPECT_EQ(noisePhi(t, 256), noisePhi(t, 0));
    EXPECT_EQ(noisePhi(t, 511), noisePhi(t, 255));
    for (int64_t i = -600; i < 600; ++i) {
        const int64_t mod = ((i % 256) + 256) % 256;
        ASSERT_EQ(noisePhi(t, i), t.permutation[size_t(mod)]) << i;
    }
    constexpr int64_t lo = std::numeric_limits<int64_t>::min(),
                      hi = std::numeric_limits<int64_t>::max();
    EXPECT_EQ(noisePhi(t, lo), noisePhi(t, 0));    // -2^63 = 0 mod 256
    EXPECT_EQ(noisePhi(t, hi), noisePhi(t, 255));  // 2^63 - 1 = 255 mod 256
}

TEST(NoiseTables, GradientLookupComposesPhi) {
    const NoiseTables t = makeNoiseTables(3);
    for (int64_t i = -5; i <= 5; ++i)
        for (int64_t j = -5; j <= 5; ++j)
            for (int64_t k = -5; k <= 5; ++k) {
                const int expected = noisePhi(t, i + noisePhi(t, j + noisePhi(t, k)));
                ASSERT_EQ(&noiseGradient(t, i, j, k), &t.gradients[size_t(expected)]);
                // Period 256 in each index.
                ASSERT_EQ(&noiseGradient(t, i + 256, j - 512, k + 768), &noiseGradient(t, i, j, k));
            }
    // Extreme indices: the sums wrap mod 2^64 (no signed overflow; UBSan checks), keeping mod 256.
    constexpr int64_t hi = std::numeric_limits<int64_t>::max();
    constexpr int64_t lo = std::numeric_limits<int64_t>::min();
    EXPECT_EQ(&noiseGradient(t, hi, hi, hi), &noiseGradient(t, 255, 255, 255));
    EXPECT_EQ(&noiseGradient(t, lo, lo, lo), &noiseGradient(t, 0, 0, 0));
}

}  // namespace
}  // namespace texmap
