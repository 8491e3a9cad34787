// The reference in bands (renderBands) and streamed to a file (core/frame_stream.h): the same
// pixels, bounds and rules as the whole frame, bit for bit, and the same file as writeFrame.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/frame_stream.h"
#include "core/scene.h"
#include "reference.h"

namespace texmap::reference {
namespace {

namespace fs = std::filesystem;

Scene exampleScene(const std::string& name) {
    auto scene = loadScene(std::string(TEXMAP_SOURCE_DIR) + "/assets/scenes/" + name);
    EXPECT_TRUE(scene) << (scene ? "" : scene.error().message);
    return scene ? std::move(*scene) : Scene{};
}

Options smallOptions() {
    Options o;
    o.width = 48;
    o.height = 27;
    o.samplesPerAxis = 2;
    o.threads = 2;
    return o;
}

void expectSameFrame(const Frame& a, const Frame& b, const std::string& what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    EXPECT_TRUE(a.rgba == b.rgba) << what;
    EXPECT_TRUE(a.region == b.region) << what;
    EXPECT_TRUE(a.lower == b.lower) << what;
    EXPECT_TRUE(a.upper == b.upper) << what;
    EXPECT_TRUE(a.boundRules == b.boundRules) << what;
}

// The bands put back together, in order.
Frame fromBands(const Scene& scene, const Options& options, int bandRows) {
    Frame whole(options.width, 0);
    int next = 0;
    const Status done = renderBands(scene, options, bandRows, [&](int first, Frame& band) {
        EXPECT_EQ(first, next);
        EXPECT_LE(band.height, bandRows);
        next = first + band.height;
        whole.height += band.height;
        whole.rgba.insert(whole.rgba.end(), band.rgba.begin(), band.rgba.end());
        whole.region.insert(whole.region.end(), band.region.begin(), band.region.end());
        whole.lower.insert(whole.lower.end(), band.lower.begin(), band.lower.end());
        whole.upper.insert(whole.upper.end(), band.upper.begin(), band.upper.end());
        whole.boundRules.insert(whole.boundRules.end(), band.boundRules.begin(),
                                band.boundRules.end());
        return Status(Ok{});
    });
    EXPECT_TRUE(done) << (done ? "" : done.error().message);
    EXPECT_EQ(next, options.height);
    return whole;
}

TEST(ReferenceBands, AreTheWholeFrameBitForBit) {
    // Discontinuities (position bounds), noise octave clamps (footprint bounds) and textures
    // (texture bounds), so every rule's rows cross band edges.
    for (const char* name : {"noise.json", "boxtextured.json", "stripes_hard.json"}) {
        const Scene scene = exampleScene(name);
        const Options options = smallOptions();
        auto whole = render(scene, options);
        ASSERT_TRUE(whole) << whole.error().message;
        ASSERT_TRUE(whole->hasBounds());
        // Some pixel must carry a widened bound, or the comparison below proves little.
        bool widened = false;
        for (uint8_t r : whole->boundRules) widened = widened || r != 0;
        EXPECT_TRUE(widened) << name;
        for (int rows : {1, 2, 5, 26, 27, 100})
            expectSameFrame(fromBands(scene, options, rows), *whole,
                            std::string(name) + " in bands of " + std::to_string(rows));
    }
}

TEST(ReferenceBands, ASinkErrorStopsTheRender) {
    const Scene scene = exampleScene("stripes_hard.json");
    int bands = 0;
    const Status stopped = renderBands(scene, smallOptions(), 4, [&](int, Frame&) {
        ++bands;
        return Status(makeError("disk full"));
    });
    ASSERT_FALSE(stopped);
    EXPECT_EQ(stopped.error().message, "disk full");
    EXPECT_EQ(bands, 1);
    EXPECT_FALSE(renderBands(scene, smallOptions(), 0, [](int, Frame&) { return Status(Ok{}); }));
}

class StreamedFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() / ("texmap-bands-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(StreamedFile, HoldsWhatWriteFrameWrites) {
    const Scene scene = exampleScene("noise.json");
    const Options options = smallOptions();
    auto whole = render(scene, options);
    ASSERT_TRUE(whole) << whole.error().message;
    for (const char* ext : {".exr", ".png"}) {
        const std::string expected = (dir_ / (std::string("whole") + ext)).string();
        const std::string streamed = (dir_ / (std::string("streamed") + ext)).string();
        ASSERT_TRUE(writeFrame(expected, *whole));
        auto writer =
            FrameStreamWriter::open(streamed, options.width, options.height, {true, true, true});
        ASSERT_TRUE(writer) << writer.error().message;
        const Status done = renderBands(scene, options, 4, [&](int, Frame& band) {
            EXPECT_FALSE(fs::exists(streamed));  // only the temporary until finish()
            return (*writer)->write(band);
        });
        ASSERT_TRUE(done) << done.error().message;
        ASSERT_TRUE((*writer)->finish());
        auto a = readFrame(streamed), b = readFrame(expected);
        ASSERT_TRUE(a && b);
        expectSameFrame(*a, *b, ext);
    }
}

TEST_F(StreamedFile, LeavesNothingWhenUnfinished) {
    const std::string path = (dir_ / "partial.exr").string();
    {
        auto writer = FrameStreamWriter::open(path, 8, 4, {true, true, true});
        ASSERT_TRUE(writer) << writer.error().message;
        Frame band(8, 2);
        band.region.assign(16, 0);
        band.lower = band.upper = band.rgba;
        band.boundRules.assign(16, 0);
        ASSERT_TRUE((*writer)->write(band));
        EXPECT_FALSE((*writer)->finish());  // 2 of 4 rows
        Frame wrongWidth(7, 1);
        EXPECT_FALSE((*writer)->write(wrongWidth));
    }
    EXPECT_TRUE(fs::is_empty(dir_)) << "a temporary or partial file was left";
}

}  // namespace
}  // namespace texmap::reference
