// The texture rule's bounds on a material whose albedo is the texel times a factor (glTF's
// baseColorFactor: albedo = factor * texel, glTF 2.0 §3.9.2). The lit colour of a Lambert surface
// is albedo * irradiance, so per channel every legal value with factor f is f times a legal value
// with factor 1: the bounds must scale by f exactly as the value does (issue 20, part 9 (a): the
// bounds ignored the factor, so a coloured factor on a mipmapped texture failed its own
// reference). The expectation is that linearity, not a number read off the code.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/frame.h"
#include "core/scene.h"
#include "reference.h"

namespace texmap::reference {
namespace {

Frame renderWithFactor(glm::dvec3 factor) {
    auto scene = loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/boxtextured.json");
    EXPECT_TRUE(scene) << scene.error().message;
    if (!scene) return {};
    for (MaterialDesc& m : scene->materials)
        if (m.kind == "gltf") m.vectors["baseColorFactor"] = factor;
    Options options;
    options.width = 128;
    options.height = 72;
    auto frame = render(*scene, options);
    EXPECT_TRUE(frame) << frame.error().message;
    return frame ? std::move(frame).value() : Frame{};
}

// BoxTextured's sampler is mipmapped (minFilter NEAREST_MIPMAP_LINEAR), so the texture rule widens
// the pixels whose LOD interval spans levels; the pixels judged by that rule alone (no silhouette
// mixing the background in) must have bounds f times those with factor 1, per channel, to float
// precision: green (f = 0) has the upper bound 0, not the texel's grey.
TEST(TexelScale, GltfFactorScalesTheTextureRulesBounds) {
    const glm::dvec3 factor(0.8, 0.0, 0.5);
    const Frame unit = renderWithFactor(glm::dvec3(1.0));
    const Frame scaled = renderWithFactor(factor);
    ASSERT_EQ(unit.rgba.size(), scaled.rgba.size());
    ASSERT_EQ(unit.lower.size(), unit.rgba.size());
    ASSERT_EQ(scaled.lower.size(), scaled.rgba.size());
    size_t widened = 0, checked = 0, wrong = 0;
    for (size_t p = 0; p < unit.rgba.size(); ++p) {
        if (unit.boundRules[p] != kRuleTexture || scaled.boundRules[p] != kRuleTexture) continue;
        ++checked;
        widened += unit.lower[p] != unit.upper[p] ? 1 : 0;
        for (int c = 0; c < 3; ++c) {
            const double f = factor[c];
            const double tol = 1e-6 * std::abs(unit.upper[p][c]) + 1e-7;  // float storage
            const bool ok = std::abs(scaled.rgba[p][c] - f * unit.rgba[p][c]) <= tol &&
                            std::abs(scaled.lower[p][c] - f * unit.lower[p][c]) <= tol &&
                            std::abs(scaled.upper[p][c] - f * unit.upper[p][c]) <= tol;
            if (!ok && wrong++ < 5)
                ADD_FAILURE() << "pixel " << p << " channel " << c << ": factor 1 ["
                              << unit.lower[p][c] << ", " << unit.upper[p][c] << "], factor " << f
                              << " [" << scaled.lower[p][c] << ", " << scaled.upper[p][c]
                              << "], expected [" << f * unit.lower[p][c] << ", "
                              << f * unit.upper[p][c] << "]";
        }
    }
    EXPECT_EQ(wrong, 0u) << "of " << checked << " pixels judged by the texture rule";
    EXPECT_GT(widened, 100u) << "the mipmapped texture widens the bounds somewhere";
}

}  // namespace
}  // namespace texmap::reference
