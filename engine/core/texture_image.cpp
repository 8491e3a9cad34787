#include "texture_image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>

#include "file_access.h"
#include "json_reader.h"  // srgbToLinear

namespace texmap {

namespace {

constexpr float kHalfMax = 65504.0f;  // largest finite IEEE 754 binary16 value

Error openError(const std::string& path, const std::string& reason) {
    return makeError(path + ": cannot open image: " + reason);
}

// Source channel for each of R, G, B, A (-1: alpha absent) from the channel count.
void channelMap(int nch, int src[4]) {
    if (nch <= 2) {
        src[0] = src[1] = src[2] = 0;
        src[3] = nch == 2 ? 1 : -1;
    } else {
        src[0] = 0, src[1] = 1, src[2] = 2;
        src[3] = nch >= 4 ? 3 : -1;
    }
}

bool isInteger(OIIO::TypeDesc t) {
    switch (t.basetype) {
        case OIIO::TypeDesc::UINT8:
        case OIIO::TypeDesc::INT8:
        case OIIO::TypeDesc::UINT16:
        case OIIO::TypeDesc::INT16:
        case OIIO::TypeDesc::UINT32:
        case OIIO::TypeDesc::INT32:
        case OIIO::TypeDesc::UINT64:
        case OIIO::TypeDesc::INT64:
            return true;
        default:
            return false;
    }
}

}  // namespace

const char* texelFormatName(TexelFormat f) {
    switch (f) {
        case TexelFormat::Rgba8Srgb:
            return "rgba8-srgb";
        case TexelFormat::Rgba8Unorm:
            return "rgba8-unorm";
        case TexelFormat::Rgba32Float:
            return "rgba32-float";
    }
    return "unknown";
}

size_t bytesPerTexel(TexelFormat f) {
    return f == TexelFormat::Rgba32Float ? 4 * sizeof(float) : 4;
}

Result<TextureImage> loadTextureImage(const std::string& path, ColorRole role) {
    if (auto why = unreadableFileReason(path)) return openError(path, *why);

    // Keep straight alpha as stored: OIIO's PNG reader would otherwise premultiply colour, and
    // 8-bit texels must reach the GPU unchanged.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        std::string reason = OIIO::geterror();
        return openError(path, reason.empty() ? "unsupported or unreadable file" : reason);
    }
    const OIIO::ImageSpec spec = in->spec();  // subimage 0, mip level 0
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return openError(path, "empty image (" + std::to_string(spec.width) + "x" +
                                   std::to_string(spec.height) + ", " +
                                   std::to_string(spec.nchannels) + " channels)");
    if (spec.depth > 1) return openError(path, "volume images are not supported");

    const int nch = spec.nchannels;
    const int used = std::min(nch, 4);  // channels beyond the 4th are not read
    int src[4];
    channelMap(used, src);
    const size_t count = size_t(spec.width) * size_t(spec.height);

    // 8-bit only when every channel is uint8 (per-channel formats may differ).
    bool allUint8 = spec.format == OIIO::TypeDesc::UINT8;
    for (const OIIO::TypeDesc& t : spec.channelformats)
        allUint8 = allUint8 && t == OIIO::TypeDesc::UINT8;

    TextureImage image;
    image.source = path;
    image.width = spec.width;
    image.height = spec.height;

    if (allUint8) {
        std::vector<uint8_t> data(count * size_t(used));
        if (!in->read_image(0, 0, 0, used, OIIO::TypeDesc::UINT8, data.data()))
            return openError(path, in->geterror());
        image.format = role == ColorRole::Color ? TexelFormat::Rgba8Srgb : TexelFormat::Rgba8Unorm;
        image.texels.resize(count * 4);
        for (size_t i = 0; i < count; ++i) {
            const uint8_t* px = &data[i * size_t(used)];
            uint8_t* out = &image.texels[i * 4];
            for (int c = 0; c < 3; ++c) out[c] = px[src[c]];
            out[3] = src[3] >= 0 ? px[src[3]] : 255;
        }
        return image;
    }

    std::vector<float> data(count * size_t(used));
    if (!in->read_image(0, 0, 0, used, OIIO::TypeDesc::FLOAT, data.data()))
        return openError(path, in->geterror());
    // Integer files are display-encoded like 8-bit ones (OIIO normalises them to [0,1]); float
    // files are scene-linear by convention (OpenEXR, Radiance).
    const bool decodeSrgb = role == ColorRole::Color && isInteger(spec.format);
    image.format = TexelFormat::Rgba32Float;
    image.texels.resize(count * 4 * sizeof(float));
    for (size_t i = 0; i < count; ++i) {
        const float* px = &data[i * size_t(used)];
        float texel[4];
        bool sanitized = false;
        for (int c = 0; c < 4; ++c) {
            float v = src[c] >= 0 ? px[src[c]] : 1.0f;
            if (std::isnan(v)) {
                v = 0.0f, sanitized = true;
            } else if (std::isinf(v)) {
                v = v > 0 ? kHalfMax : -kHalfMax, sanitized = true;
            } else if (decodeSrgb && c < 3) {
                v = float(srgbToLinear(v));
            }
            texel[c] = v;
        }
        if (sanitized) ++image.sanitizedTexels;
        std::memcpy(&image.texels[i * sizeof texel], texel, sizeof texel);
    }
    return image;
}

}  // namespace texmap
