// The memory estimate's arithmetic against answers worked by hand (docs/memory.md).
#include "core/memory_estimate.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "core/frame.h"

namespace texmap::memory {
namespace {

TEST(MemoryEstimate, MipChainsFollowTheSpecsSizing) {
    EXPECT_EQ(mipChainTexels(1, 1), 1u);
    EXPECT_EQ(mipChainTexels(4, 4), 16u + 4u + 1u);
    // 5x3 -> 2x1 -> 1x1: 15 + 2 + 1.
    EXPECT_EQ(mipChainTexels(5, 3), 18u);
    // 3D: 4^3 -> 2^3 -> 1: 64 + 8 + 1.
    EXPECT_EQ(mipChainTexels(4, 4, 4), 73u);
    EXPECT_EQ(mipChainTexels(256, 256, 1, false), 65536u);
    // A square power-of-two chain is (4^(n+1) - 1) / 3 texels: 1024^2 -> 1398101.
    EXPECT_EQ(mipChainTexels(1024, 1024), (uint64_t(1) << 22) / 3);
}

TEST(MemoryEstimate, PixelSizesAreTheFramesVectors) {
    EXPECT_EQ(kFramePixelBytes, sizeof(glm::vec4));
    // rgba, lower, upper, region, boundRules (core/frame.h).
    EXPECT_EQ(kReferencePixelBytes, 3 * sizeof(glm::vec4) + sizeof(uint32_t) + sizeof(uint8_t));
}

TEST(MemoryEstimate, TheWholeReferenceFrameAt20000Squared) {
    // OpenEXR's two line buffers (one thread) of 16 rows, raw and compressed, at 48 bytes a pixel.
    EXPECT_EQ(kExrWriterRowBytes, 2u * 16 * 2 * 48);
    const uint64_t lineBuffers = uint64_t(20000) * 3072;
    // The request: 4e8 pixels at 53 + 48 bytes = 40.4e9 bytes held whole.
    const Estimate whole = referenceBand(20000, 20000, false, 1);
    EXPECT_EQ(whole.total(), uint64_t(400000000) * (53 + 48) + lineBuffers);
    // Streamed: (64 MiB - 2 * 20000 * 53) / (20000 * (53 + 48)) = 32.17 -> 32 rows a band.
    EXPECT_EQ(streamBandRows(20000, 20000), 32);
    const Estimate band = referenceBand(20000, 32, true, 1);
    const uint64_t bandBytes = uint64_t(20000) * 34 * 53 + uint64_t(20000) * 32 * 48;
    EXPECT_EQ(band.total(), bandBytes + lineBuffers);
    EXPECT_LE(bandBytes, kStreamBandBytes);
    // Two line buffers per OpenEXR thread.
    EXPECT_EQ(referenceBand(20000, 32, true, 4).total(), bandBytes + 4 * lineBuffers);
}

TEST(MemoryEstimate, BandRowsStayInsideTheImage) {
    EXPECT_EQ(streamBandRows(64, 48), 48);  // a small frame is one band
    EXPECT_EQ(streamBandRows(1, 1), 1);
    EXPECT_GE(streamBandRows(1 << 20, 10), 1);  // a row over the band size: one row a band
    // A smaller band: (1 MiB - 2 * 256 * 53) / (256 * 101) = 39.5 -> 39 rows.
    EXPECT_EQ(streamBandRows(256, 1000, uint64_t(1) << 20), 39);
}

TEST(MemoryEstimate, GpuCaptureCountsTheLargerTarget) {
    // 1280x720 at 4 spp renders 2560x1440: 3686400 pixels * 53, plus the filtered frame
    // (921600 * 21) and the written image (921600 * 8).
    const Estimate e = gpuCapture(1280, 720, 2);
    EXPECT_EQ(e.total(), uint64_t(3686400) * 53 + uint64_t(921600) * 21 + uint64_t(921600) * 8);
    EXPECT_EQ(gpuCapture(10, 10, 1).total(), uint64_t(100) * (53 + 8));
    // The largest request the parser lets through (2^20 squared at 2^20 spp) saturates instead of
    // wrapping round to a small number.
    EXPECT_EQ(gpuCapture(1 << 20, 1 << 20, 1 << 10).total(), UINT64_MAX);
}

TEST(MemoryEstimate, ParsesSizesInBinaryUnits) {
    EXPECT_EQ(*parseByteSize("4G"), uint64_t(4) << 30);
    EXPECT_EQ(*parseByteSize("512M"), uint64_t(512) << 20);
    EXPECT_EQ(*parseByteSize("64KiB"), uint64_t(64) << 10);
    EXPECT_EQ(*parseByteSize("2TB"), uint64_t(2) << 40);
    EXPECT_EQ(*parseByteSize("1.5G"), uint64_t(3) << 29);
    EXPECT_EQ(*parseByteSize("1000"), 1000u);
    EXPECT_EQ(*parseByteSize("1000B"), 1000u);
    for (const char* bad : {"", "G", "4X", "-1G", "0", "4GG", "1.2.3M", "0.1", "1e3", "8388608T",
                            "99999999999999999999999"})
        EXPECT_FALSE(parseByteSize(bad)) << bad;
}

TEST(MemoryEstimate, FormatsBytes) {
    EXPECT_EQ(formatBytes(900), "900 B");
    EXPECT_EQ(formatBytes(1536), "1.5 KiB");
    EXPECT_EQ(formatBytes(uint64_t(4) << 30), "4.0 GiB");
}

TEST(MemoryEstimate, TheRefusalNamesTheEstimateTheLimitAndTheLargestParts) {
    Estimate e;
    e.add("small", 1);
    e.add("frame", uint64_t(3) << 30);
    e.add("bvh", uint64_t(1) << 20);
    e.add("nothing", 0);  // not a term
    EXPECT_EQ(e.terms.size(), 3u);
    EXPECT_TRUE(checkLimit(e, e.total(), "request", "given"));
    const Status refused =
        checkLimit(e, uint64_t(1) << 30, "reference at 20000x20000", "--memory-limit 1G");
    ASSERT_FALSE(refused);
    const std::string& m = refused.error().message;
    EXPECT_NE(m.find("reference at 20000x20000 needs an estimated 3.0 GiB"), std::string::npos)
        << m;
    EXPECT_NE(m.find("above the limit of 1.0 GiB (--memory-limit 1G)"), std::string::npos) << m;
    EXPECT_NE(m.find("frame 3.0 GiB, bvh 1.0 MiB, small 1 B."), std::string::npos) << m;
    // The process's own memory is summed apart, not listed as a part of the request.
    e.addBase("libraries", uint64_t(2) << 30);
    const std::string withBase = checkLimit(e, 1, "r", "l").error().message;
    EXPECT_NE(withBase.find("needs an estimated 5.0 GiB"), std::string::npos) << withBase;
    EXPECT_NE(withBase.find("frame 3.0 GiB, bvh 1.0 MiB, small 1 B; beside 2.0 GiB the process"),
              std::string::npos)
        << withBase;
}

TEST(MemoryEstimate, TheMachineHasSomeMemoryAvailable) {
    EXPECT_GT(availableBytes(), 0u);
}

}  // namespace
}  // namespace texmap::memory
