// Unit tests of the reference Perlin noise, fBm and turbulence: the lecture's properties and the
// stiff cases (non-finite and huge coordinates, negative cells, cell faces, the footprint clamp).
#include "noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace texmap::reference {
namespace {

constexpr NoiseWeight kWeights[] = {NoiseWeight::Hermite, NoiseWeight::Quintic};

const char* weightName(NoiseWeight w) {
    return w == NoiseWeight::Hermite ? "hermite" : "quintic";
}

const NoiseTables& tables0() {
    static const NoiseTables t = makeNoiseTables(0);
    return t;
}

// Uniform in [lo, hi)^3 from the project's deterministic PRNG.
glm::dvec3 randomPoint(SplitMix64& rng, double lo, double hi) {
    const double x = rng.nextDouble(), y = rng.nextDouble(), z = rng.nextDouble();
    return glm::dvec3(lo) + (hi - lo) * glm::dvec3(x, y, z);
}

// The lecture's sum written out directly, independently of perlinNoise's reduction and unrolled
// loop: corners from std::floor, the gradient from noiseGradient, the weight from noiseWeight.
double bruteForceNoise(const NoiseTables& t, const glm::dvec3& p, NoiseWeight w) {
    const double i0 = std::floor(p.x), j0 = std::floor(p.y), k0 = std::floor(p.z);
    double sum = 0.0;
    for (int di = 0; di < 2; ++di)
        for (int dj = 0; dj < 2; ++dj)
            for (int dk = 0; dk < 2; ++dk) {
                const double i = i0 + di, j = j0 + dj, k = k0 + dk;
                const glm::dvec3 d(p.x - i, p.y - j, p.z - k);
                const glm::dvec3& g = noiseGradient(t, int64_t(i), int64_t(j), int64_t(k));
                sum += noiseWeight(d.x, w) * noiseWeight(d.y, w) * noiseWeight(d.z, w) *
                       glm::dot(g, d);
            }
    return sum;
}

TEST(PerlinNoise, WeightFunctions) {
    for (NoiseWeight w : kWeights) {
        SCOPED_TRACE(weightName(w));
        EXPECT_EQ(noiseWeight(0.0, w), 1.0);
        EXPECT_EQ(noiseWeight(1.0, w), 0.0);
        EXPECT_EQ(noiseWeight(-1.0, w), 0.0);
        EXPECT_EQ(noiseWeight(1.5, w), 0.0);
        EXPECT_EQ(noiseWeight(-7.0, w), 0.0);
        EXPECT_EQ(noiseWeight(std::nan(""), w), 0.0);
        EXPECT_EQ(noiseWeight(std::numeric_limits<double>::infinity(), w), 0.0);
        EXPECT_NEAR(noiseWeight(0.5, w), 0.5, 1e-15);  // both are symmetric about (1/2, 1/2)
        for (double t = 0.0; t < 1.0; t += 1.0 / 64) {
            EXPECT_EQ(noiseWeight(t, w), noiseWeight(-t, w));
            EXPECT_NEAR(noiseWeight(t, w) + noiseWeight(1.0 - t, w), 1.0, 1e-15);
        }
    }
    EXPECT_NEAR(noiseWeight(0.25, NoiseWeight::Hermite), 2 * 0.015625 - 3 * 0.0625 + 1, 1e-15);
    EXPECT_NEAR(noiseWeight(0.25, NoiseWeight::Quintic),
                1 - (6 * std::pow(0.25, 5) - 15 * std::pow(0.25, 4) + 10 * std::pow(0.25, 3)),
                1e-15);
}

TEST(PerlinNoise, ZeroAtEveryLatticePoint) {
    const NoiseTables& t = tables0();
    for (NoiseWeight w : kWeights)
        for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j)
                for (int k = -3; k <= 3; ++k)
                    ASSERT_EQ(perlinNoise(t, glm::dvec3(i, j, k), w), 0.0)
                        << weightName(w) << " " << i << " " << j << " " << k;
}

// The port check: perlinNoise against the 8-corner sum written out in the test, at cell centres
// (where every corner counts with weight 1/8) and at random points, negative cells included.
TEST(PerlinNoise, MatchesBruteForceEightCornerSum) {
    const NoiseTables& t = tables0();
    int nonZero = 0;
    for (NoiseWeight w : kWeights) {
        for (int i = -4; i <= 4; ++i)
            for (int j = -4; j <= 4; ++j)
                for (int k = -4; k <= 4; ++k) {
                    const glm::dvec3 p(i + 0.5, j + 0.5, k + 0.5);
                    const double n = perlinNoise(t, p, w);
                    ASSERT_NEAR(n, bruteForceNoise(t, p, w), 1e-15) << i << " " << j << " " << k;
                    nonZero += n != 0.0;
                }
        SplitMix64 rng(99);
        for (int n = 0; n < 20000; ++n) {
            const glm::dvec3 p = randomPoint(rng, -300.0, 300.0);
            ASSERT_NEAR(perlinNoise(t, p, w), bruteForceNoise(t, p, w), 1e-13)
                << p.x << " " << p.y << " " << p.z;
        }
    }
    EXPECT_GT(nonZero, 2 * 9 * 9 * 9 - 10);  // the check is not vacuous
    // The cell centre itself, by hand: omega(1/2)^3 = 1/8 for every corner, so
    // n = (1/8) sum_corners Gamma . (+-1/2, +-1/2, +-1/2).
    const glm::dvec3 c(2.5, -1.5, 0.5);
    double byHand = 0.0;
    for (int di = 0; di < 2; ++di)
        for (int dj = 0; dj < 2; ++dj)
            for (int dk = 0; dk < 2; ++dk)
                byHand += 0.125 * glm::dot(noiseGradient(t, 2 + di, -2 + dj, 0 + dk),
                                           glm::dvec3(0.5 - di, 0.5 - dj, 0.5 - dk));
    EXPECT_NEAR(perlinNoise(t, c, NoiseWeight::Hermite), byHand, 1e-15);
    EXPECT_NEAR(perlinNoise(t, c, NoiseWeight::Quintic), byHand, 1e-15);
}

TEST(PerlinNoise, NegativeCoordinatesUseFloor) {
    const NoiseTables& t = tables0();
    // In (-1, 0) the cell is i = -1 (floor), not 0 (truncation): the corners are -1 and 0.
    for (NoiseWeight w : kWeights) {
        const glm::dvec3 p(-0.3125, -0.6875, -0.125);  // dyadic: p + 256 is exact
        double floorSum = 0.0, truncSum = 0.0;
        for (int di = 0; di < 2; ++di)
            for (int dj = 0; dj < 2; ++dj)
                for (int dk = 0; dk < 2; ++dk) {
                    const glm::dvec3 cf(-1 + di, -1 + dj, -1 + dk), ct(di, dj, dk);
                    const glm::dvec3 df = p - cf, dt = p - ct;
                    floorSum += noiseWeight(df.x, w) * noiseWeight(df.y, w) * noiseWeight(df.z, w) *
                                glm::dot(noiseGradient(t, -1 + di, -1 + dj, -1 + dk), df);
                    truncSum += noiseWeight(dt.x, w) * noiseWeight(dt.y, w) * noiseWeight(dt.z, w) *
                                glm::dot(noiseGradient(t, di, dj, dk), dt);
                }
        EXPECT_NEAR(perlinNoise(t, p, w), floorSum, 1e-15);
        EXPECT_GT(std::abs(floorSum - truncSum), 1e-3);  // the two really differ here
        // phi(-1) = phi(255): the cell at -1 is the cell at 255.
        EXPECT_EQ(perlinNoise(t, p, w), perlinNoise(t, p + glm::dvec3(256.0), w));
    }
}

TEST(PerlinNoise, ContinuousAcrossCellFaces) {
    const NoiseTables& t = tables0();
    SplitMix64 rng(5);
    double worst = 0.0;
    for (NoiseWeight w : kWeights)
        for (int n = 0; n < 200; ++n) {
            const glm::dvec3 base = randomPoint(rng, -20.0, 20.0);
            for (int axis = 0; axis < 3; ++axis) {
                glm::dvec3 lo = base, hi = base;
                const double c = std::round(base[axis]);  // an integer: a cell face
                lo[axis] = c - 1e-9;
                hi[axis] = c + 1e-9;
                const double jump = std::abs(perlinNoise(t, lo, w) - perlinNoise(t, hi, w));
                worst = std::max(worst, jump);
                ASSERT_LT(jump, 1e-7) << weightName(w) << " axis " << axis << " at " << c;
            }
        }
    std::printf("[ noise    ] largest change across a face over 2e-9: %.3g\n", worst);
}

TEST(PerlinNoise, BoundedBySqrt3Over2) {
    const NoiseTables& t = tables0();
    const double bound = std::sqrt(3.0) / 2.0;
    for (NoiseWeight w : kWeights) {
        SplitMix64 rng(2024);
        double maxAbs = 0.0;
        for (int n = 0; n < 1000000; ++n) {
            const double v = std::abs(perlinNoise(t, randomPoint(rng, -50.0, 50.0), w));
            maxAbs = std::max(maxAbs, v);
        }
        std::printf("[ noise    ] %s: max |n| over 1e6 points in [-50,50]^3 = %.6f (bound %.6f)\n",
                    weightName(w), maxAbs, bound);
        EXPECT_LE(maxAbs, bound);
        EXPECT_GT(maxAbs, 0.3);  // not degenerate
    }
}

TEST(PerlinNoise, PeriodicWith256) {
    const NoiseTables& t = tables0();
    SplitMix64 rng(11);
    for (NoiseWeight w : kWeights)
        for (int n = 0; n < 500; ++n) {
            // Dyadic points (multiples of 2^-20): p + 256k is exact, so the values are identical.
            glm::dvec3 p = randomPoint(rng, -50.0, 50.0);
            const glm::dvec3 dyadic = glm::round(p * 1048576.0) / 1048576.0;
            const double n0 = perlinNoise(t, dyadic, w), g0 = perlinNoise(t, p, w);
            for (int k : {-3, -1, 1, 2, 1000}) {
                for (int axis = 0; axis < 3; ++axis) {
                    glm::dvec3 q = dyadic, r = p;
                    q[axis] += 256.0 * k;
                    r[axis] += 256.0 * k;
                    ASSERT_EQ(perlinNoise(t, q, w), n0) << "k " << k << " axis " << axis;
                    // Generic points: p + 256k rounds to the ulp of |p + 256k| / 2 (1.1e-13 for
                    // |k| <= 3, 1.5e-11 for k = 1000), times |grad n| <= ~3.
                    const double tol = std::abs(k) <= 3 ? 1e-12 : 1e-10;
                    ASSERT_NEAR(perlinNoise(t, r, w), g0, tol) << "k " << k << " axis " << axis;
                }
                const glm::dvec3 all = dyadic + glm::dvec3(256.0 * k, -256.0 * k, 512.0 * k);
                ASSERT_EQ(perlinNoise(t, all, w), n0) << "k " << k;
            }
        }
}

TEST(PerlinNoise, NonFiniteCoordinatesGiveZero) {
    const NoiseTables& t = tables0();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (NoiseWeight w : kWeights)
        for (double bad : {nan, inf, -inf})
            for (int axis = 0; axis < 3; ++axis) {
                glm::dvec3 p(0.3, 1.7, -2.2);
                p[axis] = bad;
                EXPECT_EQ(perlinNoise(t, p, w), 0.0) << weightName(w) << " " << bad << " " << axis;
                FractalParams f;
                f.octaves = 4;
                f.weight = w;
                EXPECT_EQ(fbm(t, p, f), 0.0);
                EXPECT_EQ(turbulence(t, p, f, 0.01), 0.0);
            }
}

TEST(PerlinNoise, HugeCoordinatesAreFiniteAndPeriodic) {
    const NoiseTables& t = tables0();
    const double bound = std::sqrt(3.0) / 2.0;
    const double big[] = {3e9,
                          -3e9,
                          3e9 + 0.5,
                          1e20,
                          -1e20,
                          9223372036854775808.0,   // 2^63: int64 conversion would be UB
                          18446744073709551616.0,  // 2^64
                          1e300,
                          std::numeric_limits<double>::max(),
                          -std::numeric_limits<double>::max(),
                          -1e-300,  // tiny negative: cell -1, fraction 1 - 1e-300 = 1 (rounded)
                          std::numeric_limits<double>::denorm_min()};
    for (NoiseWeight w : kWeights)
        for (double b : big)
            for (int axis = 0; axis < 3; ++axis) {
                glm::dvec3 p(0.37, 1.61, -2.23);
                p[axis] = b;
                const double n = perlinNoise(t, p, w);
                EXPECT_TRUE(std::isfinite(n)) << b;
                EXPECT_LE(std::abs(n), bound) << b;
                // The reduction is exact: n(b) = n(b mod 256).
                glm::dvec3 reduced = p;
                reduced[axis] = std::fmod(b, 256.0);
                EXPECT_EQ(n, perlinNoise(t, reduced, w)) << b;
            }
    // 3e9 = 0 mod 256 (3e9 = 2^9 * 5859375), so n(3e9 + 0.5, y, z) = n(0.5, y, z) exactly.
    for (NoiseWeight w : kWeights) {
        EXPECT_EQ(perlinNoise(t, {3e9 + 0.5, 1.25, 2.75}, w), perlinNoise(t, {0.5, 1.25, 2.75}, w));
        EXPECT_NE(perlinNoise(t, {0.5, 1.25, 2.75}, w), 0.0);
    }
}

// The one-sided second differences of n along x at a face x = i (h = 1e-4). Hermite's omega'' is
// -6 at |t| = 0 and +6 at |t| -> 1 (0 beyond), so n_xx jumps at faces; the quintic's omega'' is 0
// at both ends, so n is C2 and only the O(h) error of the one-sided differences remains.
TEST(PerlinNoise, SecondDerivativeJumpAtCellFaces) {
    const NoiseTables& t = tables0();
    const double h = 1e-4;
    double worst[2] = {0.0, 0.0};
    SplitMix64 rng(77);
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 b = randomPoint(rng, -10.0, 10.0);
        const double x = std::round(b.x);
        for (int wi = 0; wi < 2; ++wi) {
            const NoiseWeight w = kWeights[wi];
            auto at = [&](double dx) { return perlinNoise(t, {x + dx, b.y, b.z}, w); };
            const double right = (at(2 * h) - 2 * at(h) + at(0)) / (h * h);
            const double left = (at(0) - 2 * at(-h) + at(-2 * h)) / (h * h);
            worst[wi] = std::max(worst[wi], std::abs(right - left));
        }
    }
    std::printf(
        "[ noise    ] largest n_xx jump at a face over 200 points: hermite %.4f, "
        "quintic %.4f\n",
        worst[0], worst[1]);
    EXPECT_LT(worst[1], 0.05);
    EXPECT_GT(worst[0], 10.0 * worst[1]);
    EXPECT_GT(worst[0], 1.0);  // Hermite's really is discontinuous
}

TEST(PerlinNoise, GridMatchesPointwiseAndThreadsAgree) {
    const NoiseTables& t = tables0();
    const int nx = 67, ny = 41;
    const double z = 3.3, spacing = 0.173;
    for (NoiseWeight w : kWeights) {
        std::vector<float> one(size_t(nx * ny), -9.0f), many(size_t(nx * ny), -9.0f),
            tooMany(size_t(nx * ny), -9.0f);
        perlinNoiseGrid(t, w, nx, ny, z, spacing, one.data(), 1);
        perlinNoiseGrid(t, w, nx, ny, z, spacing, many.data(), 4);
        perlinNoiseGrid(t, w, nx, ny, z, spacing, tooMany.data(), 1000);  // more threads than rows
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx; ++x) {
                const size_t i = size_t(y) * nx + x;
                ASSERT_EQ(one[i], float(perlinNoise(t, {x * spacing, y * spacing, z}, w)));
                ASSERT_EQ(many[i], one[i]);
                ASSERT_EQ(tooMany[i], one[i]);
            }
    }
    float untouched = 5.0f;
    perlinNoiseGrid(t, NoiseWeight::Hermite, 0, 10, 0.0, 1.0, &untouched, 4);
    perlinNoiseGrid(t, NoiseWeight::Hermite, 10, 0, 0.0, 1.0, &untouched, 4);
    EXPECT_EQ(untouched, 5.0f);
}

// ---- fBm and turbulence ----

double plainSum(const NoiseTables& t, const glm::dvec3& p, const FractalParams& f, bool absolute) {
    double sum = 0.0;
    for (int o = 0; o < f.octaves; ++o) {
        const double n = perlinNoise(t, std::pow(f.lacunarity, o) * p, f.weight);
        sum += std::pow(f.gain, o) * (absolute ? std::abs(n) : n);
    }
    return sum;
}

// Measures the mean of |n| over one period as documented at kTurbulenceMeanHermite, checks the
// hard-coded constants reproduce it, and that other seeds' means are within 2%.
TEST(NoiseFractal, MeasureTurbulenceMean) {
    auto measure = [](const NoiseTables& t, NoiseWeight w) {
        SplitMix64 rng(12345);
        double sum = 0.0;
        for (int n = 0; n < 1000000; ++n)
            sum += std::abs(perlinNoise(t, randomPoint(rng, 0.0, 256.0), w));
        return sum / 1e6;
    };
    for (NoiseWeight w : kWeights) {
        const double m0 = measure(makeNoiseTables(0), w);
        std::printf("[ noise    ] %s: mean |n| over 1e6 points, seed 0 = %.17g (constant %.17g)\n",
                    weightName(w), m0, turbulenceMean(w));
        EXPECT_NEAR(turbulenceMean(w), m0, 1e-9);
        for (uint64_t seed : {1ull, 2ull, 3ull}) {
            const double m = measure(makeNoiseTables(seed), w);
            std::printf("[ noise    ] %s: seed %llu mean |n| = %.6f (%+.2f%%)\n", weightName(w),
                        (unsigned long long)seed, m, 100.0 * (m / turbulenceMean(w) - 1.0));
            EXPECT_NEAR(m / turbulenceMean(w), 1.0, 0.02) << seed;
        }
    }
}

TEST(NoiseFractal, FootprintZeroIsThePlainSum) {
    const NoiseTables t = makeNoiseTables(2);
    SplitMix64 rng(8);
    for (NoiseWeight w : kWeights)
        for (double lacunarity : {2.0, 1.9, 3.0})
            for (int octaves : {1, 3, 6}) {
                FractalParams f;
                f.octaves = octaves;
                f.lacunarity = lacunarity;
                f.gain = 0.55;
                f.weight = w;
                for (int n = 0; n < 100; ++n) {
                    const glm::dvec3 p = randomPoint(rng, -10.0, 10.0);
                    const double fb = plainSum(t, p, f, false), tu = plainSum(t, p, f, true);
                    ASSERT_NEAR(fbm(t, p, f), fb, 1e-12);
                    ASSERT_NEAR(fbm(t, p, f, 0.0), fb, 1e-12);
                    ASSERT_NEAR(fbm(t, p, f, -1.0), fb, 1e-12);  // negative: no clamp
                    ASSERT_NEAR(turbulence(t, p, f), tu, 1e-12);
                    ASSERT_NEAR(turbulence(t, p, f, -3.0), tu, 1e-12);
                    ASSERT_NEAR(fbm(t, p, f, std::nan("")), fb, 1e-12);  // NaN: no clamp
                    ASSERT_GE(turbulence(t, p, f), 0.0);
                }
            }
    // One octave is the noise itself.
    FractalParams one;
    const glm::dvec3 p(1.3, -2.7, 0.4);
    EXPECT_EQ(fbm(t, p, one), perlinNoise(t, p, NoiseWeight::Hermite));
    EXPECT_EQ(turbulence(t, p, one), std::abs(perlinNoise(t, p, NoiseWeight::Hermite)));
}

TEST(NoiseFractal, OctaveFadesFollowTheFootprint) {
    FractalParams f;
    f.octaves = 5;
    f.lacunarity = 2.0;
    // limit = log2(0.5 / footprint): footprint 0.5 / 2^2.5 gives e = 2.5, full = 2, s(0.5) = 0.5.
    const double fp = 0.5 / std::pow(2.0, 2.5);
    EXPECT_NEAR(fractalOctaveFade(f, fp, 0), 1.0, 1e-15);
    EXPECT_NEAR(fractalOctaveFade(f, fp, 1), 1.0, 1e-15);
    EXPECT_NEAR(fractalOctaveFade(f, fp, 2), 0.5, 1e-12);
    EXPECT_EQ(fractalOctaveFade(f, fp, 3), 0.0);
    EXPECT_EQ(fractalOctaveFade(f, fp, 4), 0.0);
    // e = 2.25: s(0.25) = 0.0625 * 2.5 = 0.15625.
    EXPECT_NEAR(fractalOctaveFade(f, 0.5 / std::pow(2.0, 2.25), 2), 0.15625, 1e-12);
    // Fine footprint: every octave is representable.
    for (int o = 0; o < 5; ++o) EXPECT_EQ(fractalOctaveFade(f, 1e-9, o), 1.0);
    // Footprint of half a unit cell or more: octave 0 is already beyond Nyquist.
    for (int o = 0; o < 5; ++o) EXPECT_EQ(fractalOctaveFade(f, 0.6, o), 0.0);
    for (int o = 0; o < 5; ++o)
        EXPECT_EQ(fractalOctaveFade(f, std::numeric_limits<double>::infinity(), o), 0.0);
    // Lacunarity <= 1 has no Nyquist ordering: no clamp.
    FractalParams flat = f;
    flat.lacunarity = 1.0;
    EXPECT_EQ(fractalOctaveFade(flat, 10.0, 3), 1.0);
    EXPECT_EQ(fractalOctaveFade(f, 0.0, 5), 0.0);  // out of range octave
}

TEST(NoiseFractal, HugeFootprintLeavesTheMean) {
    const NoiseTables& t = tables0();
    SplitMix64 rng(21);
    for (NoiseWeight w : kWeights) {
        FractalParams f;
        f.octaves = 6;
        f.gain = 0.6;
        f.weight = w;
        double geometric = 0.0;
        for (int o = 0; o < f.octaves; ++o) geometric += std::pow(f.gain, o);
        for (int n = 0; n < 50; ++n) {
            const glm::dvec3 p = randomPoint(rng, -100.0, 100.0);
            for (double fp : {1.0, 1e6, std::numeric_limits<double>::infinity()}) {
                EXPECT_EQ(fbm(t, p, f, fp), 0.0);
                EXPECT_NEAR(turbulence(t, p, f, fp), turbulenceMean(w) * geometric, 1e-12);
            }
        }
    }
}

// No jump when an octave drops out: at footprints 0.5 / lacunarity^m (limit = m exactly) compare
// values just below and just above, and sweep the footprint finely.
TEST(NoiseFractal, ContinuousInTheFootprint) {
    const NoiseTables t = makeNoiseTables(1);
    SplitMix64 rng(4);
    for (NoiseWeight w : kWeights)
        for (double lacunarity : {2.0, 2.3}) {
            FractalParams f;
            f.octaves = 5;
            f.lacunarity = lacunarity;
            f.gain = 0.5;
            f.weight = w;
            for (int n = 0; n < 20; ++n) {
                const glm::dvec3 p = randomPoint(rng, -10.0, 10.0);
                for (int m = 0; m <= f.octaves; ++m) {
                    const double fp = 0.5 / std::pow(lacunarity, m);
                    const double lo = fp * (1.0 - 1e-9), hi = fp * (1.0 + 1e-9);
                    ASSERT_NEAR(fbm(t, p, f, lo), fbm(t, p, f, hi), 1e-7) << m;
                    ASSERT_NEAR(turbulence(t, p, f, lo), turbulence(t, p, f, hi), 1e-7) << m;
                }
                // Fine sweep over the whole clamp range: each step's change stays small (a
                // dropped octave would jump by up to gain^o * 0.87).
                double prevF = fbm(t, p, f, 1e-4), prevT = turbulence(t, p, f, 1e-4);
                for (double fp = 1e-4; fp < 2.0; fp *= 1.001) {
                    const double cf = fbm(t, p, f, fp), ct = turbulence(t, p, f, fp);
                    ASSERT_LT(std::abs(cf - prevF), 3e-3) << fp;
                    ASSERT_LT(std::abs(ct - prevT), 3e-3) << fp;
                    prevF = cf;
                    prevT = ct;
                }
            }
        }
}

}  // namespace
}  // namespace texmap::reference
