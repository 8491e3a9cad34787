// The GPU's Perlin noise (shaders/common/noise.glsl) against the CPU reference
// (engine/reference/noise.cpp, double precision) and the lecture's properties.
// Tolerance 1e-4: the shader sees float32 coordinates (|q| <= 64 here: ulp <= 7.6e-6; |grad n| is
// at most about 2.6, so input rounding alone gives ~2e-5), float32 gradients (2^-24 relative) and
// float arithmetic over 8 corner terms; 1e-4 is that budget with a factor of ~4 to spare.
#include "noise_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/materials/noise_family.h"
#include "gpu_fixture.h"
#include "reference/noise.h"

namespace texmap {
namespace {

constexpr double kTolerance = 1e-4;

class GpuNoise : public test::GpuTest, public ::testing::WithParamInterface<bool> {
  protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        auto probe = NoiseProbe::create(ctx(), compiler(), {0, GetParam()});
        ASSERT_TRUE(probe) << probe.error().message;
        probe_ = std::move(probe).value();
        tables_ = makeNoiseTables(0);
    }
    reference::NoiseWeight weight() const {
        return GetParam() ? reference::NoiseWeight::Quintic : reference::NoiseWeight::Hermite;
    }
    std::vector<float> gpu(const std::vector<glm::vec3>& points) {
        auto v = probe_->evaluate(points);
        EXPECT_TRUE(v) << v.error().message;
        return v ? *v : std::vector<float>(points.size(), std::nanf(""));
    }
    double cpu(const glm::dvec3& p) const { return reference::perlinNoise(tables_, p, weight()); }

    std::unique_ptr<NoiseProbe> probe_;
    NoiseTables tables_;
};

TEST_P(GpuNoise, MatchesTheReferenceIncludingNegativeCoordinates) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    std::vector<glm::vec3> points(20000);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    const auto values = gpu(points);
    double worst = 0;
    for (size_t i = 0; i < points.size(); ++i)
        worst = std::max(worst, std::abs(values[i] - cpu(glm::dvec3(points[i]))));
    std::printf("max |gpu - cpu| over 20000 points in [-50,50]^3: %.3g\n", worst);
    EXPECT_LE(worst, kTolerance);
}

TEST_P(GpuNoise, IsZeroAtEveryLatticePoint) {
    std::vector<glm::vec3> points;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k) points.push_back(glm::vec3(i, j, k));
    for (float v : gpu(points)) EXPECT_EQ(v, 0.0f);
}

// n(p + 256 k) = n(p): the hash has period 256. For each k the points lie on a grid fine enough
// to sample the noise but coarse enough that p + 256k is exact in float (24-bit significand), so
// any difference is the shader's. Beside it, the first k at which a fixed 2^-10 grid stops being
// exact (float input rounding, not the noise) is printed.
TEST_P(GpuNoise, HasPeriod256) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> u(-4, 4);
    std::uniform_int_distribution<int> frac(0, 1 << 20);
    int firstInexact = 0;
    for (int k : {1, -1, 2, -3, 16, 1000, -4096}) {
        const int intBits = int(std::ceil(std::log2(256.0 * std::abs(k) + 8.0)));
        const int fracBits = std::min(10, 24 - intBits - 1);
        // At least 2 fractional bits, so the points are not all lattice points (where n = 0).
        ASSERT_GE(fracBits, 2) << "k = " << k;
        const float step = std::ldexp(1.0f, -fracBits);
        std::vector<glm::vec3> base(500), shifted;
        for (auto& p : base)
            p = glm::vec3(u(rng) + (frac(rng) >> (20 - fracBits)) * step,
                          u(rng) + (frac(rng) >> (20 - fracBits)) * step,
                          u(rng) + (frac(rng) >> (20 - fracBits)) * step);
        for (const auto& p : base)
            shifted.push_back(p + glm::vec3(256.0f * k, -256.0f * k, 256.0f * k));
        for (size_t i = 0; i < base.size(); ++i)
            ASSERT_EQ(double(shifted[i].x) - 256.0 * k, double(base[i].x))
                << "test points must be exact";
        const auto a = gpu(base), b = gpu(shifted);
        double worst = 0;
        for (size_t i = 0; i < base.size(); ++i)
            worst = std::max(worst, double(std::abs(a[i] - b[i])));
        EXPECT_LE(worst, 1e-4) << "k = " << k << " (grid 2^-" << fracBits << ")";
        if (firstInexact == 0 && intBits + 10 > 24) firstInexact = k;
    }
    std::printf("a 2^-10 grid stops being exact in float from |k| = %d on (input rounding)\n",
                std::abs(firstInexact));
}

TEST_P(GpuNoise, IsContinuousAcrossCellFaces) {
    std::vector<glm::vec3> points;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const float e = 1e-4f;
    for (int n = 0; n < 200; ++n) {
        const int axis = n % 3;
        glm::vec3 p(u(rng) * 6 - 3, u(rng) * 6 - 3, u(rng) * 6 - 3);
        p[axis] = float(n % 7 - 3);
        glm::vec3 a = p, b = p;
        a[axis] -= e;
        b[axis] += e;
        points.push_back(a);
        points.push_back(b);
    }
    const auto v = gpu(points);
    // |grad n| <= ~2.6, so the two sides differ by at most ~5e-4 if n is continuous.
    for (size_t i = 0; i < v.size(); i += 2) EXPECT_LT(std::abs(v[i] - v[i + 1]), 6e-4) << i;
}

TEST_P(GpuNoise, StaysWithinSqrt3Over2) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-64.0f, 64.0f);
    std::vector<glm::vec3> points(1000000);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    float worst = 0;
    for (float v : gpu(points)) worst = std::max(worst, std::abs(v));
    std::printf("max |n| over 1e6 GPU samples: %.6f (bound sqrt(3)/2 = 0.866025)\n", worst);
    EXPECT_LE(worst, std::sqrt(3.0f) / 2.0f);
}

TEST_P(GpuNoise, NanInfAndHugeInputsGiveFiniteValues) {
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<glm::vec3> points = {{nan, 0, 0},           {0, inf, 0},
                                           {0, 0, -inf},          {3e9f, 0.5f, 0.5f},
                                           {-3e9f, 1e20f, 0.25f}, {3.4e38f, -3.4e38f, 1.0f}};
    const auto v = gpu(points);
    for (size_t i = 0; i < v.size(); ++i) {
        EXPECT_TRUE(std::isfinite(v[i])) << i;
        EXPECT_LE(std::abs(v[i]), 0.87f) << i;
    }
    EXPECT_EQ(v[0], 0.0f);
    EXPECT_EQ(v[1], 0.0f);
}

// Objects far from the origin: the host reduces the offset mod 256 in double (the material's
// "rebase", reduceNoiseOffset) so the shader sees small coordinates; the naive float offset is
// shown beside it. Reference: the double-precision noise at the unreduced point.
TEST_P(GpuNoise, LargeOffsetsAreRebasedOnTheHost) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0.0, 4.0);
    std::vector<glm::dvec3> local(2000);
    for (auto& p : local) p = {u(rng), u(rng), u(rng)};
    std::printf("%-10s %-22s %-22s\n", "offset", "rebased max error", "naive float max error");
    for (double distance : {1e4, 1e5, 1e6, 1e7}) {
        const glm::dvec3 offset(distance, -distance, 0.5 * distance);
        const glm::dvec3 reduced = reduceNoiseOffset(offset);
        std::vector<glm::vec3> rebased, naive;
        for (const auto& p : local) {
            rebased.push_back(glm::vec3(reduced) +
                              glm::vec3(p));  // the shader's q = scale p + offset
            naive.push_back(glm::vec3(offset) + glm::vec3(p));
        }
        const auto a = gpu(rebased), b = gpu(naive);
        double worstRebased = 0, worstNaive = 0;
        for (size_t i = 0; i < local.size(); ++i) {
            const double exact = cpu(offset + local[i]);
            worstRebased = std::max(worstRebased, std::abs(a[i] - exact));
            worstNaive = std::max(worstNaive, std::abs(b[i] - exact));
        }
        std::printf("%-10.0e %-22.3g %-22.3g\n", distance, worstRebased, worstNaive);
        EXPECT_LE(worstRebased, kTolerance) << "offset " << distance;
        if (distance >= 1e6) {
            EXPECT_GT(worstNaive, 100 * kTolerance) << "the naive offset should visibly fail";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Weights, GpuNoise, ::testing::Values(false, true),
                         [](const auto& param) { return param.param ? "Quintic" : "Hermite"; });

}  // namespace
}  // namespace texmap
