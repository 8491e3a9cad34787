#include "frame.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>

#include "file_access.h"
#include "frame_file.h"
#include "json_reader.h"  // srgbToLinear, linearToSrgb

namespace texmap {

namespace {

namespace fs = std::filesystem;
using namespace frame_file;

// Writes pixels in `spec` layout to `tmp`; on failure returns OIIO's reason.
Status writeImage(const fs::path& tmp, const OIIO::ImageSpec& spec, OIIO::TypeDesc format,
                  const void* data) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp.string());
    if (!out) return makeError(OIIO::geterror());
    if (!out->open(tmp.string(), spec)) return makeError(out->geterror());
    bool wrote = out->write_image(format, data);
    std::string writeError = wrote ? std::string() : out->geterror();
    bool closed = out->close();
    if (!wrote) return makeError(writeError);
    if (!closed) return makeError(out->geterror());
    return Ok{};
}

// Index of the channel named `name`, or -1.
int channelIndex(const OIIO::ImageSpec& spec, const char* name) {
    for (int c = 0; c < spec.nchannels; ++c)
        if (c < int(spec.channelnames.size()) && spec.channelnames[c] == name) return c;
    return -1;
}

}  // namespace

Status writeFrame(const std::string& path, const Frame& frame) {
    const std::string ext = lowerExtension(path);
    const bool png = ext == ".png", exr = ext == ".exr";
    if (!png && !exr)
        return makeError(path + ": cannot write image: unsupported extension '" + ext +
                         "' (supported: .png, .exr)");
    if (frame.width <= 0 || frame.height <= 0)
        return makeError(path + ": cannot write image: frame has no pixels (" +
                         std::to_string(frame.width) + "x" + std::to_string(frame.height) + ")");
    const size_t count = size_t(frame.width) * size_t(frame.height);
    if (frame.rgba.size() != count)
        return makeError(path + ": cannot write image: frame holds " +
                         std::to_string(frame.rgba.size()) + " pixels, expected " +
                         std::to_string(count));

    const fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) {
        fs::create_directories(target.parent_path(), ec);
        if (ec)
            return makeError(path + ": cannot create directory '" + target.parent_path().string() +
                             "': " + ec.message());
    }
    const fs::path tmp = temporaryPathFor(target);

    Status written = Ok{};
    if (png) {
        OIIO::ImageSpec spec(frame.width, frame.height, 4, OIIO::TypeDesc::UINT8);
        spec.alpha_channel = 3;
        // Without this OIIO's PNG writer divides colour by alpha (it assumes premultiplied
        // input); frames hold straight alpha, so the bytes must go out as given.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        spec.attribute("oiio:ColorSpace", "sRGB");
        std::vector<uint8_t> bytes(count * 4);
        for (size_t i = 0; i < count; ++i) {
            const glm::vec4& p = frame.rgba[i];
            for (int c = 0; c < 3; ++c) bytes[i * 4 + c] = toByte(linearToSrgb(p[c]));
            bytes[i * 4 + 3] = toByte(p.a);
        }
        written = writeImage(tmp, spec, OIIO::TypeDesc::UINT8, bytes.data());
    } else if (frame.hasBounds()) {
        const bool rules = frame.hasBoundRules();
        const int channels = 4 + (frame.hasRegions() ? 1 : 0) + 6 + (rules ? 1 : 0);
        OIIO::ImageSpec spec(frame.width, frame.height, channels, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"R", "G", "B", "A"};
        if (frame.hasRegions()) spec.channelnames.push_back("region");
        for (const char* n : {"lower.R", "lower.G", "lower.B", "upper.R", "upper.G", "upper.B"})
            spec.channelnames.push_back(n);
        if (rules) spec.channelnames.push_back("rules");
        spec.alpha_channel = 3;
        std::vector<float> pixels(count * size_t(channels));
        for (size_t i = 0; i < count; ++i) {
            float* o = &pixels[i * size_t(channels)];
            for (int c = 0; c < 4; ++c) *o++ = frame.rgba[i][c];
            if (frame.hasRegions()) *o++ = float(frame.region[i]);
            for (int c = 0; c < 3; ++c) *o++ = frame.lower[i][c];
            for (int c = 0; c < 3; ++c) *o++ = frame.upper[i][c];
            if (rules) *o++ = float(frame.boundRules[i]);
        }
        written = writeImage(tmp, spec, OIIO::TypeDesc::FLOAT, pixels.data());
    } else if (!frame.hasRegions()) {
        OIIO::ImageSpec spec(frame.width, frame.height, 4, OIIO::TypeDesc::HALF);
        spec.alpha_channel = 3;
        written = writeImage(tmp, spec, OIIO::TypeDesc::FLOAT, frame.rgba.data());
    } else {
        OIIO::ImageSpec spec(frame.width, frame.height, 5, OIIO::TypeDesc::HALF);
        spec.channelnames = {"R", "G", "B", "A", "region"};
        spec.channelformats = {OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF,
                               OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
        spec.alpha_channel = 3;
        std::vector<ExrPixelWithRegion> pixels(count);
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 4; ++c) pixels[i].rgba[c] = Imath::half(frame.rgba[i][c]);
            pixels[i].region = float(frame.region[i]);
        }
        // TypeUnknown: the buffer is already in the file's per-channel native layout.
        written = writeImage(tmp, spec, OIIO::TypeUnknown, pixels.data());
    }
    if (!written) {
        fs::remove(tmp, ec);
        return makeError(path + ": cannot write image: " + written.error().message);
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return makeError(path + ": cannot write image: rename from '" + tmp.string() +
                         "' failed: " + ec.message());
    }
    return Ok{};
}

Result<Frame> readFrame(const std::string& path) {
    const std::string ext = lowerExtension(path);
    const bool srgb = ext == ".png" || ext == ".jpg" || ext == ".jpeg";
    const bool linear = ext == ".exr" || ext == ".hdr";
    if (!srgb && !linear)
        return makeError(path + ": cannot open image: unsupported extension '" + ext +
                         "' (supported: .png, .jpg, .jpeg, .exr, .hdr)");
    if (auto why = unreadableFileReason(path))
        return makeError(path + ": cannot open image: " + *why);

    // Keep straight alpha as stored: OIIO's PNG reader would otherwise premultiply.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    if (!in) return makeError(path + ": cannot open image: " + OIIO::geterror());
    const OIIO::ImageSpec spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return makeError(path + ": cannot open image: empty image (" + std::to_string(spec.width) +
                         "x" + std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) +
                         " channels)");
    const int nch = spec.nchannels;
    const size_t count = size_t(spec.width) * size_t(spec.height);
    std::vector<float> data(count * size_t(nch));
    if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, data.data()))
        return makeError(path + ": cannot read image: " + in->geterror());
    in->close();

    // Which file channels give R, G, B, A (-1: none). Named R/G/B first, else by position
    // among the non-region channels: 1 = grey, 2 = grey + alpha, 3 = RGB, 4+ = RGBA.
    const int regionChannel = channelIndex(spec, "region");
    const int rulesChannel = channelIndex(spec, "rules");
    int src[4] = {-1, -1, -1, -1};
    int r = channelIndex(spec, "R"), g = channelIndex(spec, "G"), b = channelIndex(spec, "B");
    if (r >= 0 && g >= 0 && b >= 0) {
        src[0] = r, src[1] = g, src[2] = b;
        src[3] = channelIndex(spec, "A");
        if (src[3] < 0 && spec.alpha_channel >= 0 && spec.alpha_channel != regionChannel)
            src[3] = spec.alpha_channel;
    } else {
        std::vector<int> colour;
        for (int c = 0; c < nch; ++c)
            if (c != regionChannel && c != rulesChannel) colour.push_back(c);
        if (colour.size() == 1 || colour.size() == 2) {
            src[0] = src[1] = src[2] = colour[0];
            if (colour.size() == 2) src[3] = colour[1];
        } else if (colour.size() >= 3) {
            for (int c = 0; c < 3; ++c) src[c] = colour[c];
            if (colour.size() >= 4) src[3] = colour[3];
        }
        if (src[0] < 0) return makeError(path + ": cannot open image: no colour channels");
    }

    Frame frame(spec.width, spec.height);
    for (size_t i = 0; i < count; ++i) {
        const float* px = &data[i * size_t(nch)];
        glm::vec4& out = frame.rgba[i];
        for (int c = 0; c < 3; ++c) out[c] = srgb ? float(srgbToLinear(px[src[c]])) : px[src[c]];
        out.a = src[3] >= 0 ? px[src[3]] : 1.0f;
    }
    if (regionChannel >= 0) {
        frame.region.resize(count);
        for (size_t i = 0; i < count; ++i) {
            float v = data[i * size_t(nch) + regionChannel];
            // Ids are written exactly; anything else (negative, NaN, too large) cannot be an id
            // and is treated as "mixed" so that comparison stays conservative around it.
            frame.region[i] =
                (v >= 0.0f && v <= float(kMixedRegion)) ? uint32_t(std::lround(v)) : kMixedRegion;
        }
    }
    const int lowerR = channelIndex(spec, "lower.R"), upperR = channelIndex(spec, "upper.R");
    if (lowerR >= 0 && upperR >= 0) {
        const int lo[3] = {lowerR, channelIndex(spec, "lower.G"), channelIndex(spec, "lower.B")};
        const int hi[3] = {upperR, channelIndex(spec, "upper.G"), channelIndex(spec, "upper.B")};
        if (lo[1] < 0 || lo[2] < 0 || hi[1] < 0 || hi[2] < 0)
            return makeError(path + ": incomplete lower.*/upper.* bound channels");
        frame.lower.resize(count);
        frame.upper.resize(count);
        for (size_t i = 0; i < count; ++i) {
            const float* px = &data[i * size_t(nch)];
            for (int c = 0; c < 3; ++c) {
                frame.lower[i][c] = px[lo[c]];
                frame.upper[i][c] = px[hi[c]];
            }
            frame.lower[i].a = frame.upper[i].a = frame.rgba[i].a;
        }
    }
    if (rulesChannel >= 0) {
        frame.boundRules.resize(count);
        for (size_t i = 0; i < count; ++i) {
            const float v = data[i * size_t(nch) + rulesChannel];
            frame.boundRules[i] = v >= 0.0f && v < 256.0f ? uint8_t(v) : uint8_t(0xFF);
        }
    }
    return frame;
}

const char* boundRuleName(int index) {
    static const char* const names[kBoundRuleCount] = {"position", "footprint", "texture",
                                                       "background"};
    return index >= 0 && index < kBoundRuleCount ? names[index] : "?";
}

Frame downsample(const Frame& frame, int factor) {
    if (factor <= 1) return frame;
    const int w = frame.width / factor, h = frame.height / factor;
    Frame out(w, h);
    const bool regions = frame.hasRegions();
    if (regions) out.region.assign(size_t(w) * h, 0);
    const bool coverage = frame.hasCoverage();
    if (coverage) out.coverage.assign(size_t(w) * h, 0);
    const double norm = 1.0 / (double(factor) * factor);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double sum[4] = {0, 0, 0, 0};
            uint32_t id = regions ? frame.region[size_t(y * factor) * frame.width + x * factor] : 0;
            for (int sy = y * factor; sy < (y + 1) * factor; ++sy) {
                for (int sx = x * factor; sx < (x + 1) * factor; ++sx) {
                    const glm::vec4& p = frame.at(sx, sy);
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                    if (regions && frame.region[size_t(sy) * frame.width + sx] != id)
                        id = kMixedRegion;
                    if (coverage && frame.coverage[size_t(sy) * frame.width + sx])
                        out.coverage[size_t(y) * w + x] = 1;
                }
            }
            glm::vec4& o = out.at(x, y);
            for (int c = 0; c < 4; ++c) o[c] = float(sum[c] * norm);
            if (regions) out.region[size_t(y) * w + x] = id;
        }
    }
    return out;
}

}  // namespace texmap
