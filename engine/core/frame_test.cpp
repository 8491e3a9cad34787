#include "core/frame.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/json_reader.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class FrameIo : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("texmap_frame_test_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // Names of all entries left in the test directory (recursively).
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            names.push_back(fs::relative(e.path(), dir_).string());
        return names;
    }
    bool anyTemporary() const {
        for (const std::string& n : entries())
            if (n.find(".tmp-") != std::string::npos) return true;
        return false;
    }
    fs::path dir_;
};

Frame gradientFrame(int w, int h) {
    Frame f(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            f.at(x, y) = glm::vec4(float(x) / float(w - 1), float(y) / float(h - 1),
                                   0.5f * float(x + y) / float(w + h), 1.0f - 0.1f * float(x));
    return f;
}

TEST_F(FrameIo, PngRoundTripWithinHalfAStep) {
    Frame f = gradientFrame(9, 6);
    f.at(0, 0) = glm::vec4(0.0031308f, 0.002f, 1.0f, 0.0f);  // around the sRGB linear segment
    ASSERT_TRUE(writeFrame(path("a.png"), f));
    auto read = readFrame(path("a.png"));
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->width, 9);
    ASSERT_EQ(read->height, 6);
    EXPECT_FALSE(read->hasRegions());
    const double tol = 0.5 / 255.0 + 1e-6;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(linearToSrgb(read->at(x, y)[c]), linearToSrgb(f.at(x, y)[c]), tol)
                    << x << "," << y << " channel " << c;
            EXPECT_NEAR(read->at(x, y).a, f.at(x, y).a, tol);  // alpha is stored linearly
        }
    EXPECT_FALSE(anyTemporary());
}

TEST_F(FrameIo, PngStraightAlphaIsNotPremultiplied) {
    Frame f(1, 1);
    f.at(0, 0) = glm::vec4(1.0f, 0.2f, 0.0f, 0.5f);
    ASSERT_TRUE(writeFrame(path("alpha.png"), f));
    // Read the raw bytes: without this hint OIIO's PNG reader would premultiply them.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path("alpha.png"), &config);
    ASSERT_TRUE(in);
    uint8_t px[4];
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px));
    EXPECT_EQ(px[0], 255);
    EXPECT_EQ(px[1], std::lround(linearToSrgb(0.2) * 255.0));
    EXPECT_EQ(px[2], 0);
    EXPECT_EQ(px[3], 128);
}

TEST_F(FrameIo, ExrRoundTripIsExactForHalfValuesAndRegionIds) {
    Frame f(3, 2);
    // All of these are exactly representable in half precision.
    const glm::vec4 values[6] = {{0, 0, 0, 1},           {0.5f, 0.25f, 0.125f, 1},
                                 {2, 1024, 65504, 0.5f}, {-1, 0.0009765625f, 3.5f, 0},
                                 {1, 1, 1, 1},           {0.75f, 100, 0.001953125f, 0.25f}};
    for (int i = 0; i < 6; ++i) f.rgba[i] = values[i];
    f.region = {0, 1, 16777214, 7, 0xFFFFFF, 123456};
    ASSERT_TRUE(writeFrame(path("r.exr"), f));
    auto read = readFrame(path("r.exr"));
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->width, 3);
    ASSERT_EQ(read->height, 2);
    ASSERT_TRUE(read->hasRegions());
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(read->rgba[i], f.rgba[i]) << i;
        EXPECT_EQ(read->region[i], f.region[i]) << i;
    }
    EXPECT_FALSE(anyTemporary());
}

TEST_F(FrameIo, ExrWithoutRegionsHasFourChannels) {
    Frame f = gradientFrame(4, 4);
    ASSERT_TRUE(writeFrame(path("plain.exr"), f));
    auto in = OIIO::ImageInput::open(path("plain.exr"));
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().nchannels, 4);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
    auto read = readFrame(path("plain.exr"));
    ASSERT_TRUE(read);
    EXPECT_FALSE(read->hasRegions());
    for (size_t i = 0; i < f.rgba.size(); ++i)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(read->rgba[i][c], f.rgba[i][c], 1e-3);  // half precision
}

TEST_F(FrameIo, CreatesParentDirectoriesAndOverwrites) {
    Frame f = gradientFrame(3, 3);
    const std::string p = path("x/y/z/out.png");
    ASSERT_TRUE(writeFrame(p, f));
    EXPECT_TRUE(fs::exists(p));
    f.at(0, 0) = glm::vec4(1.0f);
    ASSERT_TRUE(writeFrame(p, f));  // rename onto an existing file
    auto read = readFrame(p);
    ASSERT_TRUE(read);
    EXPECT_NEAR(read->at(0, 0).r, 1.0f, 1e-6);
    EXPECT_FALSE(anyTemporary());
}

TEST_F(FrameIo, UnsupportedExtensionFailsAndWritesNothing) {
    Frame f = gradientFrame(2, 2);
    const std::string p = path("out.bmp");
    Status s = writeFrame(p, f);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find(p), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find(".png"), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find(".exr"), std::string::npos) << s.error().message;
    EXPECT_TRUE(entries().empty());
}

TEST_F(FrameIo, UnwritableDirectoryFails) {
    // The parent "directory" is a regular file, so it can be neither created nor written into
    // (this holds even when the tests run as root, unlike a permission check).
    std::ofstream(path("file")) << "x";
    const std::string p = path("file/out.png");
    Status s = writeFrame(p, gradientFrame(2, 2));
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find(p), std::string::npos) << s.error().message;
    EXPECT_EQ(entries(), std::vector<std::string>{"file"});
}

TEST_F(FrameIo, FailedRenameRemovesTemporary) {
    // The target is a non-empty directory: the temporary is written, but renaming fails.
    fs::create_directories(path("busy.exr/inside"));
    const std::string p = path("busy.exr");
    Status s = writeFrame(p, gradientFrame(2, 2));
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find(p), std::string::npos) << s.error().message;
    EXPECT_FALSE(anyTemporary());
    EXPECT_TRUE(fs::is_directory(p));
}

TEST_F(FrameIo, EmptyFrameIsAnError) {
    Status s = writeFrame(path("empty.png"), Frame());
    ASSERT_FALSE(s);
    EXPECT_TRUE(entries().empty());
}

TEST_F(FrameIo, ReadMissingFileNamesIt) {
    const std::string p = path("does_not_exist.png");
    auto r = readFrame(p);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find(p), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("cannot open image"), std::string::npos);
}

TEST_F(FrameIo, ReadCorruptFileNamesIt) {
    const std::string p = path("garbage.png");
    std::ofstream(p) << "this is not a png";
    auto r = readFrame(p);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find(p), std::string::npos) << r.error().message;
}

TEST_F(FrameIo, ReadGreyPngReplicatesAndAddsAlpha) {
    const std::string p = path("grey.png");
    {
        auto out = OIIO::ImageOutput::create(p);
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(2, 1, 1, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(out->open(p, spec));
        const uint8_t px[2] = {0, 188};
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
        ASSERT_TRUE(out->close());
    }
    auto r = readFrame(p);
    ASSERT_TRUE(r) << r.error().message;
    const float g = float(srgbToLinear(188.0 / 255.0));
    EXPECT_EQ(r->at(0, 0), glm::vec4(0, 0, 0, 1));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(r->at(1, 0)[c], g, 1e-6);
    EXPECT_EQ(r->at(1, 0).a, 1.0f);
}

TEST(FrameDownsample, AveragesBlocksAndMergesRegions) {
    Frame f(4, 2);
    for (int x = 0; x < 4; ++x) {
        f.at(x, 0) = glm::vec4(float(x), 0, 1, 1);
        f.at(x, 1) = glm::vec4(float(x) + 1, 2, 1, 0);
    }
    f.region = {3, 3, 3, 4, 3, 3, 4, 4};
    Frame d = downsample(f, 2);
    ASSERT_EQ(d.width, 2);
    ASSERT_EQ(d.height, 1);
    EXPECT_EQ(d.at(0, 0), glm::vec4(1.0f, 1.0f, 1.0f, 0.5f));  // (0+1+1+2)/4
    EXPECT_EQ(d.at(1, 0), glm::vec4(3.0f, 1.0f, 1.0f, 0.5f));  // (2+3+3+4)/4
    ASSERT_TRUE(d.hasRegions());
    EXPECT_EQ(d.region[0], 3u);
    EXPECT_EQ(d.region[1], kMixedRegion);
}

TEST(FrameDownsample, FactorOneCopiesAndPartialBlocksAreDropped) {
    Frame f(5, 3);
    for (size_t i = 0; i < f.rgba.size(); ++i) f.rgba[i] = glm::vec4(float(i));
    Frame same = downsample(f, 1);
    EXPECT_EQ(same.rgba, f.rgba);
    Frame d = downsample(f, 2);
    EXPECT_EQ(d.width, 2);
    EXPECT_EQ(d.height, 1);
    EXPECT_FALSE(d.hasRegions());
    EXPECT_EQ(d.at(1, 0), glm::vec4((2.0f + 3.0f + 7.0f + 8.0f) / 4.0f));
}

}  // namespace
}  // namespace texmap
