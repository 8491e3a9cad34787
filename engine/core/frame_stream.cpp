#include "frame_stream.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "frame_file.h"
#include "json_reader.h"  // linearToSrgb

namespace texmap {

namespace fs = std::filesystem;
using namespace frame_file;

struct FrameStreamWriter::Impl {
    std::string path;
    fs::path tmp;
    int width = 0, height = 0;
    bool png = false;
    FrameChannels channels;
    int exrChannels = 0;
    std::unique_ptr<OIIO::ImageOutput> out;
    bool open = false, finished = false;
};

FrameStreamWriter::FrameStreamWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

FrameStreamWriter::~FrameStreamWriter() {
    if (!impl_ || impl_->finished) return;
    if (impl_->open) impl_->out->close();
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
}

Result<std::unique_ptr<FrameStreamWriter>> FrameStreamWriter::open(const std::string& path,
                                                                   int width, int height,
                                                                   const FrameChannels& channels) {
    const std::string ext = lowerExtension(path);
    if (ext != ".png" && ext != ".exr")
        return makeError(path + ": cannot write image: unsupported extension '" + ext +
                         "' (supported: .png, .exr)");
    if (width <= 0 || height <= 0)
        return makeError(path + ": cannot write image: frame has no pixels (" +
                         std::to_string(width) + "x" + std::to_string(height) + ")");
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    impl->width = width;
    impl->height = height;
    impl->png = ext == ".png";
    impl->channels = channels;
    const fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) {
        fs::create_directories(target.parent_path(), ec);
        if (ec)
            return makeError(path + ": cannot create directory '" + target.parent_path().string() +
                             "': " + ec.message());
    }
    impl->tmp = temporaryPathFor(target);

    OIIO::ImageSpec spec;
    if (impl->png) {
        spec = OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as writeFrame
        spec.attribute("oiio:ColorSpace", "sRGB");
    } else if (channels.bounds) {
        impl->exrChannels = 4 + (channels.regions ? 1 : 0) + 6 + (channels.boundRules ? 1 : 0);
        spec = OIIO::ImageSpec(width, height, impl->exrChannels, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"R", "G", "B", "A"};
        if (channels.regions) spec.channelnames.push_back("region");
        for (const char* n : {"lower.R", "lower.G", "lower.B", "upper.R", "upper.G", "upper.B"})
            spec.channelnames.push_back(n);
        if (channels.boundRules) spec.channelnames.push_back("rules");
    } else if (!channels.regions) {
        spec = OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::HALF);
    } else {
        spec = OIIO::ImageSpec(width, height, 5, OIIO::TypeDesc::HALF);
        spec.channelnames = {"R", "G", "B", "A", "region"};
        spec.channelformats = {OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF, OIIO::TypeDesc::HALF,
                               OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
    }
    spec.alpha_channel = 3;
    impl->out = OIIO::ImageOutput::create(impl->tmp.string());
    if (!impl->out) return makeError(path + ": cannot write image: " + OIIO::geterror());
    if (!impl->out->open(impl->tmp.string(), spec)) {
        const std::string error = impl->out->geterror();
        fs::remove(impl->tmp, ec);
        return makeError(path + ": cannot write image: " + error);
    }
    impl->open = true;
    return std::unique_ptr<FrameStreamWriter>(new FrameStreamWriter(std::move(impl)));
}

Status FrameStreamWriter::write(const Frame& band) {
    Impl& s = *impl_;
    const size_t count = size_t(band.width) * size_t(band.height);
    if (band.width != s.width || band.height <= 0 || rows_ + band.height > s.height ||
        band.rgba.size() != count)
        return makeError(s.path + ": cannot write image: band of " + std::to_string(band.width) +
                         "x" + std::to_string(band.height) + " at row " + std::to_string(rows_) +
                         " does not fit " + std::to_string(s.width) + "x" +
                         std::to_string(s.height));
    if ((s.channels.regions && !band.hasRegions()) || (s.channels.bounds && !band.hasBounds()) ||
        (s.channels.boundRules && !band.hasBoundRules()))
        return makeError(s.path + ": cannot write image: the band lacks a channel the file has");
    const int ybegin = rows_, yend = rows_ + band.height;
    bool wrote = false;
    if (s.png) {
        std::vector<uint8_t> bytes(count * 4);
        for (size_t i = 0; i < count; ++i) {
            const glm::vec4& p = band.rgba[i];
            for (int c = 0; c < 3; ++c) bytes[i * 4 + c] = toByte(linearToSrgb(p[c]));
            bytes[i * 4 + 3] = toByte(p.a);
        }
        wrote = s.out->write_scanlines(ybegin, yend, 0, OIIO::TypeDesc::UINT8, bytes.data());
    } else if (s.channels.bounds) {
        std::vector<float> pixels(count * size_t(s.exrChannels));
        for (size_t i = 0; i < count; ++i) {
            float* o = &pixels[i * size_t(s.exrChannels)];
            for (int c = 0; c < 4; ++c) *o++ = band.rgba[i][c];
            if (s.channels.regions) *o++ = float(band.region[i]);
            for (int c = 0; c < 3; ++c) *o++ = band.lower[i][c];
            for (int c = 0; c < 3; ++c) *o++ = band.upper[i][c];
            if (s.channels.boundRules) *o++ = float(band.boundRules[i]);
        }
        wrote = s.out->write_scanlines(ybegin, yend, 0, OIIO::TypeDesc::FLOAT, pixels.data());
    } else if (!s.channels.regions) {
        wrote = s.out->write_scanlines(ybegin, yend, 0, OIIO::TypeDesc::FLOAT, band.rgba.data());
    } else {
        std::vector<ExrPixelWithRegion> pixels(count);
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 4; ++c) pixels[i].rgba[c] = Imath::half(band.rgba[i][c]);
            pixels[i].region = float(band.region[i]);
        }
        wrote = s.out->write_scanlines(ybegin, yend, 0, OIIO::TypeUnknown, pixels.data());
    }
    if (!wrote) return makeError(s.path + ": cannot write image: " + s.out->geterror());
    rows_ = yend;
    return Ok{};
}

Status FrameStreamWriter::finish() {
    Impl& s = *impl_;
    if (rows_ != s.height)
        return makeError(s.path + ": cannot write image: " + std::to_string(rows_) + " of " +
                         std::to_string(s.height) + " rows written");
    s.open = false;
    if (!s.out->close()) return makeError(s.path + ": cannot write image: " + s.out->geterror());
    std::error_code ec;
    fs::rename(s.tmp, s.path, ec);
    if (ec)
        return makeError(s.path + ": cannot write image: rename from '" + s.tmp.string() +
                         "' failed: " + ec.message());
    s.finished = true;
    return Ok{};
}

}  // namespace texmap
