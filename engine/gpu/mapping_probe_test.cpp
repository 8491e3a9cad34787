// The GPU's texture mappings (shaders/common/mapping.glsl, through a compute probe) at the stiff
// points the reference's tests pin down: the seam, the poles, radii off by 1e-7; and against the
// reference elsewhere. Tolerance 2^-11 in u and v: the spec's bound for atan and acos (4096 ULP,
// about 1e-3 rad near pi: 1.6e-4 in u, 3.1e-4 in v).
#include "mapping_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "../../shaders/shared/gpu_types.h"
#include "gpu_fixture.h"
#include "reference/materials/mapping.h"
#include "reference/pole_facet_points.h"

namespace texmap {
namespace {

const double kTolerance = std::ldexp(1.0, -11);

class GpuMapping : public test::GpuTest {
  protected:
    void SetUp() override {
        test::GpuTest::SetUp();
        auto probe = MappingProbe::create(ctx(), compiler());
        ASSERT_TRUE(probe) << probe.error().message;
        probe_ = std::move(probe).value();
    }
    std::unique_ptr<MappingProbe> probe_;
};

TEST_F(GpuMapping, SeamPolesAndRadiusOffByOneInTenMillionStayFiniteAndInRange) {
    std::vector<glm::vec4> points = {{1, 0, 0, 1e-3}, {1, -0.0f, 0, 1e-3}, {1, -1e-30f, 0, 1e-3}};
    for (float s : {1.0f - 1e-7f, 1.0f, 1.0f + 1e-7f})
        for (float z : {1.0f, -1.0f}) {
            points.push_back({0, 0, z * s, 1e-3f});
            points.push_back({1e-9f, 1e-9f, z * s, 1e-3f});
        }
    auto r = probe_->evaluate({gpu::kMappingSpherical}, points);
    ASSERT_TRUE(r) << r.error().message;
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::vec4 v = (*r)[i];
        for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(v[c])) << i << " " << c;
        EXPECT_GE(v.x, 0.0f) << i;
        EXPECT_LE(v.x, 1.0f) << i;
        EXPECT_GE(v.y, 0.0f) << i;
        EXPECT_LE(v.y, 1.0f) << i;
    }
    EXPECT_EQ((*r)[0].x, 0.0f) << "the seam itself has u = 0";
    EXPECT_EQ((*r)[7].x, 0.0f) << "the pole has u = 0";
    EXPECT_EQ((*r)[7].y, 1.0f) << "the north pole has v = 1";
    EXPECT_EQ((*r)[9].y, 0.0f) << "the south pole has v = 0";
}

// Random points near the unit sphere: the GPU's u and v within 2^-11 of the reference's (away
// from the seam, where either side is right).
TEST_F(GpuMapping, SphericalMatchesTheReference) {
    std::mt19937 rng(7);
    std::normal_distribution<float> n(0.0f, 1.0f);
    std::vector<glm::vec4> points;
    while (points.size() < 4096) {
        glm::vec3 p(n(rng), n(rng), n(rng));
        if (glm::length(p) < 1e-3f) continue;
        p = glm::normalize(p) * 1.5f + glm::vec3(0.25f, -0.5f, 1.0f);
        points.push_back(glm::vec4(p, 1e-3f));
    }
    const MappingProbeInput input{gpu::kMappingSpherical, {0.25f, -0.5f, 1.0f}, 1.5f};
    auto r = probe_->evaluate(input, points);
    ASSERT_TRUE(r) << r.error().message;
    int compared = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3 p(glm::vec3(points[i]));
        const reference::MappedUv ref = reference::sphericalUv(
            p, {1e-3, 0, 0}, {0, 1e-3, 1e-3}, glm::dvec3(glm::vec3(input.centre)), 1.5);
        if (ref.uv.x < 1e-3 || ref.uv.x > 1.0 - 1e-3) continue;
        ++compared;
        EXPECT_NEAR((*r)[i].x, ref.uv.x, kTolerance) << i;
        EXPECT_NEAR((*r)[i].y, ref.uv.y, kTolerance) << i;
    }
    EXPECT_GT(compared, 4000);
}

// The globe's facets near the mapping's poles (pole_facet_points.h): the GPU's (u, v) at a point on
// a facet must be the exact sphere's where the camera ray meets it, within a texel of the 2048 x
// 1024 map: the facet point stands for its direction from the centre (issue 20, part 9 (c); with
// (z - zc) / r unnormalised, v was about two texels off). The spec's acos error (2^-11 in v, a
// half texel) is inside that. u as in the reference's test: beyond 3 degrees of the pole.
TEST_F(GpuMapping, PointsOnTheGlobesFacetsNearThePolesMapAsTheExactSpheres) {
    const Mesh mesh = makeUvSphere(96, 192);
    constexpr double kPi = std::numbers::pi;
    const std::vector<test::PoleFacetPoint> facets = test::poleFacetPoints(
        mesh, 10.0 * kPi / 180.0, 3.6 * glm::normalize(glm::dvec3(0.2, 0.3, 1.0)));
    ASSERT_GT(facets.size(), 100u);
    std::vector<glm::vec4> points;
    for (const test::PoleFacetPoint& f : facets)
        points.push_back(glm::vec4(glm::vec3(f.onFacet), 1e-3f));
    auto r = probe_->evaluate({gpu::kMappingSpherical, glm::vec3(0.0f), 1.0f}, points);
    ASSERT_TRUE(r) << r.error().message;
    double worstV = 0.0, worstU = 0.0;
    for (size_t i = 0; i < facets.size(); ++i) {
        worstV = std::max(worstV, std::abs((*r)[i].y - facets[i].sphereUv.y) / test::kGlobeTexelV);
        if (facets[i].poleDistance > 3.0 * kPi / 180.0)
            worstU = std::max(worstU, test::wrappedDistance((*r)[i].x, facets[i].sphereUv.x) /
                                          test::kGlobeTexelU);
    }
    std::printf("%zu facet points on the GPU: v off by up to %.3f texels, u by %.3f\n",
                facets.size(), worstV, worstU);
    EXPECT_LE(worstV, 1.0) << "texels of v";
    EXPECT_LE(worstU, 1.0) << "texels of u";
}

}  // namespace
}  // namespace texmap
