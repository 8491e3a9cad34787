// The position rule (Frame::lower/upper at discontinuities, Options::positionTolerance) against a
// case worked out by hand: a sliver thinner than the tolerance that passes between the rule's 3x3
// grid of sample points. The rasterizer snaps each vertex by up to the tolerance, so any triangle
// whose projection meets the square of half-size delta around a sample may cover it
// (tracer_coverage.cpp derives this); the sliver's colour must be inside the bounds (issue 20,
// part 9 (b)); and a crack along a T-junction, through which the surface behind may show, which a
// watertight seam does not open (engine.json had a pixel whose GPU value was the surface behind
// such a crack's).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/scene.h"
#include "reference.h"

namespace texmap::reference {
namespace {

// Camera at (0, 0, 5) looking down -z with a 60 degree vertical fov on a 9x9 image: the centre
// pixel (4, 4) has its centre on the axis, and one pixel at z = 0 is w = 2 * 5 * tan(30 deg) / 9
// world units. delta = 4/256 pixel (the default positionTolerance) is delta * w in the world.
// The sliver's x runs from 0.3 delta to 0.7 delta (at y = 0, 0.4 to 0.6 delta): the grid's
// points at x offsets -delta, 0 and +delta all miss it, while it meets the square [-delta,
// delta]^2. A blue quad from half a pixel right of the centre makes the pixel a discontinuity
// (its right neighbour is covered), so the rule applies. Colour = albedo * ambient 1: red
// (1, 0, 0) on the sliver, black background.
TEST(PositionRule, ASliverBetweenTheSamplePointsIsInTheBounds) {
    const double w = 2.0 * 5.0 * std::tan(std::numbers::pi / 6.0) / 9.0;
    const double delta = 4.0 / 256.0;
    const double a = 0.3 * delta * w, b = 0.7 * delta * w, m = 0.5 * delta * w;
    const std::string sliver = "[[" + std::to_string(a) + ", -3, 0], [" + std::to_string(b) +
                               ", -3, 0], [" + std::to_string(m) + ", 3, 0]]";
    const std::string quadX = std::to_string(0.5 * w);
    const std::string json = R"({"camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov": 60},
        "objects": [
          {"mesh": {"triangles": {"positions": )" +
                             sliver + R"(, "uvs": [[0, 0], [1, 0], [0, 1]]}},
           "material": {"kind": "stripes", "width": 0.5, "colors": [[1, 0, 0], [1, 0, 0]]}},
          {"mesh": {"triangles": {"positions": [[)" +
                             quadX + R"(, -3, 0], [3, -3, 0], [3, 3, 0], [)" + quadX +
                             R"(, -3, 0], [3, 3, 0], [)" + quadX + R"(, 3, 0]],
             "uvs": [[0, 0], [1, 0], [1, 1], [0, 0], [1, 1], [0, 1]]}},
           "material": {"kind": "stripes", "width": 0.5, "colors": [[0, 0, 1], [0, 0, 1]]}}],
        "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
    auto scene = parseScene(json, "sliver.json");
    ASSERT_TRUE(scene) << scene.error().message;
    Options options;
    options.width = options.height = 9;
    options.positionTolerance = delta;
    auto frame = render(*scene, options);
    ASSERT_TRUE(frame) << frame.error().message;
    const size_t centre = 4 * 9 + 4;
    EXPECT_EQ(frame->rgba[centre].r, 0.0f) << "the centre sample misses the sliver";
    ASSERT_TRUE(frame->hasBounds());
    EXPECT_TRUE(frame->boundRules[centre] & kRulePosition);
    EXPECT_NEAR(frame->upper[centre].r, 1.0f, 1e-6f)
        << "the sliver's red (the rasterizer may snap it over the sample)";
    EXPECT_EQ(frame->lower[centre].r, 0.0f);
}

// Two front quads at z = 0 (red on the left, blue on the right, separate objects) meeting along
// x = L, 0.3 delta pixel right of the centre pixel's centre, in front of a green plane at z = -1.
// Watertight: both quads have the edge (L, -3)-(L, 3), so vertex snapping moves it alike and no
// gap opens: green is not legal. T-junction: the right quad has an extra vertex (L, 0.5) on that
// line, so the left quad's edge is shared by nobody and the two sides snap apart: a gap of up to
// 2 delta may show the green plane at the centre pixel.
std::string seamScene(bool tJunction) {
    const double w = 2.0 * 5.0 * std::tan(std::numbers::pi / 6.0) / 9.0;
    const std::string L = std::to_string(0.3 * (4.0 / 256.0) * w);
    const std::string left = "[[-3, -3, 0], [" + L + ", -3, 0], [" + L + ", 3, 0], [-3, -3, 0], [" +
                             L + ", 3, 0], [-3, 3, 0]]";
    const std::string right = tJunction
                                  ? "[[" + L + ", -3, 0], [3, -3, 0], [" + L + ", 0.5, 0], [" + L +
                                        ", 0.5, 0], [3, -3, 0], [3, 3, 0], [" + L +
                                        ", 0.5, 0], [3, 3, 0], [" + L + ", 3, 0]]"
                                  : "[[" + L + ", -3, 0], [3, -3, 0], [3, 3, 0], [" + L +
                                        ", -3, 0], [3, 3, 0], [" + L + ", 3, 0]]";
    const std::string uvs6 = "[[0, 0], [1, 0], [1, 1], [0, 0], [1, 1], [0, 1]]";
    const std::string uvsRight =
        tJunction ? "[[0, 0], [1, 0], [0, 1], [0, 0], [1, 0], [1, 1], [0, 0], [1, 1], [0, 1]]"
                  : uvs6;
    const auto object = [](const std::string& positions, const std::string& uvs,
                           const std::string& colour) {
        return R"({"mesh": {"triangles": {"positions": )" + positions + R"(, "uvs": )" + uvs +
               R"(}}, "material": {"kind": "stripes", "width": 0.5, "colors": [)" + colour + ", " +
               colour + "]}}";
    };
    return R"({"camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov": 60}, "objects": [)" +
           object(left, uvs6, "[1, 0, 0]") + ", " + object(right, uvsRight, "[0, 0, 1]") + ", " +
           object("[[-9, -9, -1], [9, -9, -1], [9, 9, -1], [-9, -9, -1], [9, 9, -1], [-9, 9, -1]]",
                  uvs6, "[0, 1, 0]") +
           R"(], "ambient": [1, 1, 1], "environment": {"color": [0, 0, 0]}})";
}

TEST(PositionRule, ATJunctionsCrackShowsTheSurfaceBehindAWatertightSeamDoesNot) {
    for (bool tJunction : {false, true}) {
        auto scene = parseScene(seamScene(tJunction), "seam.json");
        ASSERT_TRUE(scene) << scene.error().message;
        Options options;
        options.width = options.height = 9;
        options.positionTolerance = 4.0 / 256.0;
        auto frame = render(*scene, options);
        ASSERT_TRUE(frame) << frame.error().message;
        const size_t centre = 4 * 9 + 4;
        ASSERT_TRUE(frame->hasBounds());
        EXPECT_EQ(frame->rgba[centre].g, 0.0f) << "the centre sample sees a front quad";
        EXPECT_TRUE(frame->boundRules[centre] & kRulePosition);
        if (tJunction)
            EXPECT_NEAR(frame->upper[centre].g, 1.0f, 1e-6f) << "the green plane through the crack";
        else
            EXPECT_EQ(frame->upper[centre].g, 0.0f) << "a watertight seam opens no crack";
    }
}

}  // namespace
}  // namespace texmap::reference
