// The stripes kind's variant (specialization constant 0 of materials/stripes.glsl): hard or
// smooth by "blend", and uniform where both colours are equal as the GPU sees them (float32),
// whatever the blend, since every blend of a colour with itself is that colour.
#include <gtest/gtest.h>

#include "materials/stripes.h"
#include "scene.h"

namespace texmap {
namespace {

uint32_t stripesVariant(const std::string& members) {
    auto scene = parseScene(R"({"camera": {"position": [0, 0, 4]}, "objects": [{"mesh": "sphere",
        "material": {"kind": "stripes", "width": 0.3, )" +
                                members + "}}]}",
                            TEXMAP_SOURCE_DIR "/assets/scenes/test.json");
    EXPECT_TRUE(scene) << scene.error().message;
    if (!scene) return ~0u;
    return findMaterialKind("stripes")->variant(scene->materials[0]);
}

TEST(StripesVariant, BlendPicksHardOrSmooth) {
    EXPECT_EQ(stripesVariant(R"("colors": [[1,1,1],[0,0,0]])"), StripesKind::kSmooth);
    EXPECT_EQ(stripesVariant(R"("colors": [[1,1,1],[0,0,0]], "blend": "hard")"),
              StripesKind::kHard);
}

TEST(StripesVariant, EqualColoursAreUniformWhateverTheBlend) {
    EXPECT_EQ(stripesVariant(R"("colors": ["#a4a4a4", "#a4a4a4"])"), StripesKind::kUniform);
    EXPECT_EQ(stripesVariant(R"("colors": [[0.2,0.4,0.6],[0.2,0.4,0.6]], "blend": "hard")"),
              StripesKind::kUniform);
    EXPECT_EQ(stripesVariant(R"("colors": [[0.2,0.4,0.6],[0.2,0.4,0.6]], "antialias": true)"),
              StripesKind::kUniform);
}

// Colours that differ in double but round to the same float32 are one colour on the GPU; one
// float32 step apart they are two.
TEST(StripesVariant, EqualityIsTakenInFloat32) {
    EXPECT_EQ(stripesVariant(R"("colors": [[0.5,0.5,0.5],[0.5000000000001,0.5,0.5]])"),
              StripesKind::kUniform);
    EXPECT_EQ(stripesVariant(R"("colors": [[0.5,0.5,0.5],[0.50000006,0.5,0.5]])"),
              StripesKind::kSmooth);
}

}  // namespace
}  // namespace texmap
