// The reference's texture mappings (materials/mapping.h) against values worked out by hand from
// the lecture's formulas, and the stiff points: the seam, the poles, radii off by 1e-7.
#include "materials/mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/mesh.h"
#include "pole_facet_points.h"

namespace texmap::reference {
namespace {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kZero(0.0), kDx(1e-3, 0.0, 0.0), kDy(0.0, 1e-3, 0.0);

// phi = k * 45 degrees on the equator: u = (phi mod 2 pi) / 2 pi = k / 8 for k = 0..7
// (atan2 covers the x < 0 half: an atan of y / x would give k = 3 and k = 7 the same u).
TEST(SphericalUv, AzimuthInEighths) {
    for (int k = 0; k < 8; ++k) {
        const double phi = k * kPi / 4.0;
        const MappedUv m = sphericalUv({std::cos(phi), std::sin(phi), 0.0}, kDx, kDy, kZero, 1.0);
        EXPECT_NEAR(m.uv.x, k / 8.0, 1e-15) << k;
        EXPECT_NEAR(m.uv.y, 0.5, 1e-15) << k;  // theta = pi / 2
    }
}

// v = (pi - theta) / pi: 1 at the north pole (z = r), 0 at the south, 3/4 at theta = pi / 4;
// and the centre and radius are those given.
TEST(SphericalUv, LatitudeAndFrame) {
    const glm::dvec3 c(10.0, -2.0, 3.0);
    const double r = 2.0;
    const double t = kPi / 4.0;
    const MappedUv m =
        sphericalUv(c + r * glm::dvec3(std::sin(t), 0.0, std::cos(t)), kDx, kDy, c, r);
    EXPECT_NEAR(m.uv.y, 0.75, 1e-15);
    EXPECT_NEAR(m.uv.x, 0.0, 1e-15);
}

// Derivatives by the chain rule at (1, 0, 0) of the unit sphere: dP = (0, e, 0) turns phi by e
// (du = e / 2 pi); dP = (0, 0, e) turns theta by -e (dv = e / pi).
TEST(SphericalUv, DerivativesOnTheEquator) {
    const double e = 1e-3;
    const MappedUv m = sphericalUv({1.0, 0.0, 0.0}, {0.0, e, 0.0}, {0.0, 0.0, e}, kZero, 1.0);
    EXPECT_NEAR(m.dx.x, e / (2.0 * kPi), 1e-18);
    EXPECT_NEAR(m.dx.y, 0.0, 1e-18);
    EXPECT_NEAR(m.dy.x, 0.0, 1e-18);
    EXPECT_NEAR(m.dy.y, e / kPi, 1e-18);
}

// Points exactly on the seam (y = yc, x > xc: u = 0, also for y = -0) and just below it (u just
// under 1, never 1); at the poles (x = xc, y = yc: u = 0, v = 1 or 0) with finite derivatives;
// and radii r (1 +- 1e-7), where |z - zc| / r leaves [-1, 1] and the clamp keeps acos defined.
TEST(SphericalUv, SeamPolesAndRadiusOffByOneInTenMillion) {
    const MappedUv seam = sphericalUv({1.0, 0.0, 0.0}, kDx, kDy, kZero, 1.0);
    EXPECT_EQ(seam.uv.x, 0.0);
    const MappedUv negativeZero = sphericalUv({1.0, -0.0, 0.0}, kDx, kDy, kZero, 1.0);
    EXPECT_EQ(negativeZero.uv.x, 0.0);
    const MappedUv below = sphericalUv({1.0, -1e-300, 0.0}, kDx, kDy, kZero, 1.0);
    EXPECT_LT(below.uv.x, 1.0);
    EXPECT_GT(below.uv.x, 0.999);
    for (double s : {1.0 - 1e-7, 1.0, 1.0 + 1e-7})
        for (double z : {1.0, -1.0}) {
            const MappedUv pole = sphericalUv({0.0, 0.0, z * s}, kDx, kDy, kZero, 1.0);
            EXPECT_EQ(pole.uv.x, 0.0);
            // acos is steep at 1: 1 - 1e-7 is 4.5e-4 rad from the pole, v within 1.5e-4 of it.
            EXPECT_NEAR(pole.uv.y, z > 0 ? 1.0 : 0.0, s == 1.0 ? 0.0 : 1.5e-4) << s;
            for (double d : {pole.dx.x, pole.dx.y, pole.dy.x, pole.dy.y})
                EXPECT_TRUE(std::isfinite(d));
            const MappedUv near = sphericalUv({1e-9, 1e-9, z * s}, kDx, kDy, kZero, 1.0);
            EXPECT_GE(near.uv.y, 0.0);
            EXPECT_LE(near.uv.y, 1.0);
            EXPECT_TRUE(std::isfinite(near.dx.x) && std::isfinite(near.dy.y));
        }
}

// Cylindrical: u as the sphere's, v = (z - zlo) / (zhi - zlo); planar: the box's x and y.
TEST(CylindricalAndPlanarUv, AgainstTheBox) {
    const glm::dvec3 lo(-1.0, -2.0, -4.0), hi(1.0, 2.0, 4.0);
    const MappedUv c = cylindricalUv({0.0, 1.0, 2.0}, {0.0, 0.0, 0.8}, kDy, kZero, lo, hi);
    EXPECT_NEAR(c.uv.x, 0.25, 1e-15);
    EXPECT_NEAR(c.uv.y, 0.75, 1e-15);
    EXPECT_NEAR(c.dx.y, 0.1, 1e-15);
    const MappedUv p = planarUv({0.5, 1.0, 7.0}, {0.2, 0.0, 0.0}, {0.0, 0.4, 0.0}, lo, hi);
    EXPECT_NEAR(p.uv.x, 0.75, 1e-15);
    EXPECT_NEAR(p.uv.y, 0.75, 1e-15);
    EXPECT_NEAR(p.dx.x, 0.1, 1e-15);
    EXPECT_NEAR(p.dy.y, 0.1, 1e-15);
}

// The globe's mesh (96 rings, 192 segments) near the mapping's poles: a point on a facet lies
// inside the sphere, and the lecture's formula is for a point on it; the point stands for its
// direction from the centre. So its (u, v) must be the exact sphere's where the same camera ray
// meets it (pole_facet_points.h, computed without the code under test), within a texel of the
// globe's 2048 x 1024 map. With theta = acos((z - zc) / r) unnormalised, v was up to about two
// texels off there (issue 20, part 9 (c)). u: within a texel where the facet point's direction and
// the ray's hit are apart by less than a texel's width of arc, i.e. everywhere beyond 3 degrees of
// the pole (nearer, a texel of u is a shorter arc than the facets' own depth below the sphere).
TEST(SphericalUv, PointsOnTheGlobesFacetsNearThePolesMapAsTheExactSpheres) {
    const Mesh mesh = makeUvSphere(96, 192);
    const std::vector<test::PoleFacetPoint> points = test::poleFacetPoints(
        mesh, 10.0 * kPi / 180.0, 3.6 * glm::normalize(glm::dvec3(0.2, 0.3, 1.0)));
    ASSERT_GT(points.size(), 100u);
    double worstV = 0.0, worstU = 0.0;
    for (const test::PoleFacetPoint& p : points) {
        const MappedUv m = sphericalUv(p.onFacet, kDx, kDy, kZero, 1.0);
        worstV = std::max(worstV, std::abs(m.uv.y - p.sphereUv.y) / test::kGlobeTexelV);
        if (p.poleDistance > 3.0 * kPi / 180.0)
            worstU =
                std::max(worstU, test::wrappedDistance(m.uv.x, p.sphereUv.x) / test::kGlobeTexelU);
    }
    std::printf("%zu facet points: v off by up to %.3f texels, u by %.3f\n", points.size(), worstV,
                worstU);
    EXPECT_LE(worstV, 1.0) << "texels of v";
    EXPECT_LE(worstU, 1.0) << "texels of u";
}

}  // namespace
}  // namespace texmap::reference
