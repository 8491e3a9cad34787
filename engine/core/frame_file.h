#pragma once
// What writeFrame (frame.cpp) and FrameStreamWriter (frame_stream.cpp) share about the files they
// write, so that a streamed frame has the same layout as one written whole.

#include <unistd.h>

#include <Imath/half.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

namespace texmap::frame_file {

inline std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// An 8-bit channel: 0 for NaN and below, 255 from 1 up, else round(unit * 255).
inline uint8_t toByte(double unit) {
    if (!(unit > 0.0)) return 0;  // !(x > 0) also catches NaN
    if (unit >= 1.0) return 255;
    return uint8_t(std::lround(unit * 255.0));
}

// One EXR pixel in the file's native layout when region ids are written: the colour as half, the
// id as a 32-bit float (ids below 2^24 are exact in a float's 24-bit significand).
struct ExrPixelWithRegion {
    Imath::half rgba[4];
    float region;
};
static_assert(sizeof(ExrPixelWithRegion) == 12);

// A name next to the target that keeps the extension (OIIO picks the format by it) and is unique
// per process and call (one counter for every writer), so concurrent writers never share a
// temporary.
inline std::filesystem::path temporaryPathFor(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    std::string name = target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter.fetch_add(1)) + target.extension().string();
    return target.parent_path() / name;
}

}  // namespace texmap::frame_file
