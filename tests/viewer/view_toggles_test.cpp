// The viewer's bump, Gouraud/Phong and environment toggles (tools/texmap/view_toggles.h) on the
// scenes that show them (bump.json, phong.json, envmap.json): a press changes the override list and
// the rendered frame; a second press gives the scene's own frame back bit for bit, since the
// overrides then say what the scene says (Gouraud/Phong) or nothing at all (the bump's override is
// removed). Rendered headless with the renderer the viewer draws with; the validation layer must
// stay silent (GpuTest).
#include "view_toggles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/scene.h"
#include "gpu/capture.h"
#include "gpu/renderer.h"
#include "gpu_fixture.h"

namespace texmap {
namespace {

constexpr int kWidth = 160, kHeight = 90;

std::string scenePath(const std::string& name) {
    return std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + name + ".json";
}

Scene load(const std::string& path, const std::vector<std::string>& overrides) {
    auto scene = loadScene(path, overrides);
    EXPECT_TRUE(scene) << scene.error().message;
    return scene ? *scene : Scene();
}

Frame render(const Scene& scene) {
    auto renderer = Renderer::create(test::gpuContext(), test::shaderCompiler(), scene);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return {};
    auto frame = captureFrame(**renderer, {kWidth, kHeight, 1});
    EXPECT_TRUE(frame) << frame.error().message;
    return frame ? *frame : Frame();
}

bool bitIdentical(const Frame& a, const Frame& b) {
    return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0;
}

size_t differingPixels(const Frame& a, const Frame& b) {
    size_t n = 0;
    for (size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i)
        n += a.rgba[i] != b.rgba[i] ? 1 : 0;
    return n;
}

// The toggle `key` as offered for `scene`: its state, or "" when it is not offered.
std::string stateOf(const SceneToggles& toggles, const Scene& scene, char key) {
    for (const ToggleInfo& t : toggles.available(scene))
        if (t.key == key) return t.state;
    return "";
}

class ViewToggles : public test::GpuTest {};

TEST_F(ViewToggles, BumpOffChangesTheFrameAndOnAgainIsTheScenesFrameBitForBit) {
    const std::string path = scenePath("bump");
    const Scene scene = load(path, {});
    SceneToggles toggles;
    // In the scene's order of materials (by name: height-map, noise, vector-map).
    EXPECT_EQ(stateOf(toggles, scene, 'U'), "height, noise, map");
    // A bumped material is Phong only: the shading toggle is not offered while the bumps are on.
    EXPECT_EQ(stateOf(toggles, scene, 'G'), "");
    EXPECT_FALSE(toggles.press('G', scene));

    ASSERT_TRUE(toggles.press('U', scene));
    const std::string none = R"(.bump={"source": "none"})";
    EXPECT_EQ(toggles.overrides(),
              (std::vector<std::string>{"materials.height-map" + none, "materials.noise" + none,
                                        "materials.vector-map" + none}));
    const Scene off = load(path, toggles.overrides());
    for (const MaterialDesc& m : off.materials)
        EXPECT_EQ(m.surface.bump.source, BumpSource::None) << m.name;
    EXPECT_EQ(stateOf(toggles, off, 'U'), "off");
    EXPECT_EQ(stateOf(toggles, off, 'G'), "phong");

    const Frame original = render(scene);
    const Frame flat = render(off);
    ASSERT_EQ(original.rgba.size(), size_t(kWidth * kHeight));
    ASSERT_EQ(flat.rgba.size(), original.rgba.size());
    // The bump turns normals only: the same pixels are covered, shaded differently.
    EXPECT_EQ(flat.coverage, original.coverage);
    EXPECT_GT(differingPixels(flat, original), 0u) << "bump off did not change the frame";

    ASSERT_TRUE(toggles.press('U', off));
    EXPECT_TRUE(toggles.overrides().empty());
    EXPECT_TRUE(bitIdentical(render(load(path, toggles.overrides())), original))
        << "pressing the bump toggle twice did not give the scene's frame back";
}

// With the bumps off the materials may be made Gouraud; turning the bumps on again restores their
// own (Phong) shading with them, so the scene loads (Gouraud with a bump is an error).
TEST_F(ViewToggles, BumpOnAgainAfterGouraudRestoresTheScenesShading) {
    const std::string path = scenePath("bump");
    SceneToggles toggles;
    ASSERT_TRUE(toggles.press('U', load(path, {})));
    ASSERT_TRUE(toggles.press('G', load(path, toggles.overrides())));
    const Scene gouraud = load(path, toggles.overrides());
    for (const MaterialDesc& m : gouraud.materials)
        EXPECT_EQ(m.surface.shading, ShadingRate::PerVertex) << m.name;
    ASSERT_TRUE(toggles.press('U', gouraud));
    EXPECT_TRUE(toggles.overrides().empty());
    EXPECT_TRUE(loadScene(path, toggles.overrides()));
}

TEST_F(ViewToggles, GouraudPhongFlipsEachMaterialAndTwiceIsTheScenesFrameBitForBit) {
    const std::string path = scenePath("phong");
    const Scene scene = load(path, {});
    SceneToggles toggles;
    EXPECT_EQ(stateOf(toggles, scene, 'G'), "gouraud, phong");
    EXPECT_EQ(stateOf(toggles, scene, 'U'), "") << "phong.json has no bump";

    ASSERT_TRUE(toggles.press('G', scene));
    EXPECT_EQ(toggles.overrides(), (std::vector<std::string>{"materials.gouraud.shading=phong",
                                                             "materials.phong.shading=gouraud"}));
    const Scene swapped = load(path, toggles.overrides());
    ASSERT_EQ(swapped.materials.size(), scene.materials.size());
    for (size_t i = 0; i < scene.materials.size(); ++i)
        EXPECT_NE(swapped.materials[i].surface.shading, scene.materials[i].surface.shading)
            << scene.materials[i].name;

    const Frame original = render(scene);
    const Frame flipped = render(swapped);
    ASSERT_EQ(original.rgba.size(), size_t(kWidth * kHeight));
    ASSERT_EQ(flipped.rgba.size(), original.rgba.size());
    EXPECT_EQ(flipped.coverage, original.coverage);
    EXPECT_GT(differingPixels(flipped, original), 0u) << "Gouraud/Phong did not change the frame";

    ASSERT_TRUE(toggles.press('G', swapped));
    EXPECT_EQ(toggles.overrides(), (std::vector<std::string>{"materials.gouraud.shading=gouraud",
                                                             "materials.phong.shading=phong"}));
    EXPECT_TRUE(bitIdentical(render(load(path, toggles.overrides())), original))
        << "pressing the Gouraud/Phong toggle twice did not give the scene's frame back";
}

// The environment toggle on envmap.json: off sets reflectance 0 on both reflecting materials, so
// the scene reflects nothing (no cube; the lat-long background again) and the frame changes; on
// again removes the overrides and gives the scene's own frame back bit for bit. A reflecting
// material is Phong only, so the shading toggle is offered only with the reflections off (and the
// bumped box's bump off).
TEST_F(ViewToggles, EnvironmentReflectionOffAndOn) {
    const std::string path = scenePath("envmap");
    const Scene scene = load(path, {});
    SceneToggles toggles;
    EXPECT_EQ(stateOf(toggles, scene, 'E'), "on");
    EXPECT_EQ(stateOf(toggles, scene, 'G'), "");
    ASSERT_TRUE(toggles.press('E', scene));
    EXPECT_EQ(toggles.overrides(), (std::vector<std::string>{"materials.bumped-steel.reflectance=0",
                                                             "materials.mirror.reflectance=0"}));
    const Scene off = load(path, toggles.overrides());
    EXPECT_FALSE(sceneReflects(off));
    EXPECT_EQ(stateOf(toggles, off, 'E'), "off");
    EXPECT_EQ(stateOf(toggles, off, 'G'), "phong") << "the mirror sphere may be Gouraud now";

    const Frame original = render(scene);
    const Frame matte = render(off);
    ASSERT_EQ(original.rgba.size(), size_t(kWidth * kHeight));
    ASSERT_EQ(matte.rgba.size(), original.rgba.size());
    EXPECT_EQ(matte.coverage, original.coverage);
    EXPECT_GT(differingPixels(matte, original), size_t(kWidth * kHeight) / 20)
        << "reflections off did not change the frame";

    ASSERT_TRUE(toggles.press('E', off));
    EXPECT_TRUE(toggles.overrides().empty());
    EXPECT_TRUE(bitIdentical(render(load(path, toggles.overrides())), original))
        << "pressing the environment toggle twice did not give the scene's frame back";
}

}  // namespace
}  // namespace texmap
