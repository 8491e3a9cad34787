// texmap reference and texmap compare: the CPU reference renderer, and the comparison of frames.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "commands.h"
#include "core/compare.h"
#include "core/frame_stream.h"
#include "core/scene.h"
#include "core/texture_frame.h"
#include "core/texture_image.h"
#include "memory_check.h"
#include "reference/reference.h"

namespace texmap::cli {

// The reference is written in bands as it is made (reference.h renderBands, core/frame_stream.h),
// so its memory is the scene's and one band's, whatever the size (docs/memory.md).
int commandReference(const Args& a) {
    if (a.positional.size() != 1)
        return fail("reference takes one scene file\n" + std::string(kUsage), kExitUsage);
    auto scene = loadScene(a.positional[0], a.overrides);
    if (!scene) return fail(scene.error().message);
    printSceneNotes(*scene);
    const std::string out = a.out.empty() ? "out/" + scene->name + ".ref.exr" : a.out;
    // Bands of kStreamBandBytes, or of half what a lower limit leaves beside the scene and the
    // writer's fixed buffers (a band of no rows).
    const int writerThreads = int(std::max(1u, std::thread::hardware_concurrency()));
    memory::Estimate estimate = sceneEstimate(*scene, false, true);
    const uint64_t limit = memoryLimit(a),
                   fixed = estimate.total() +
                           memory::referenceBand(a.width, 0, true, writerThreads).total();
    uint64_t bandBytes = memory::kStreamBandBytes;
    if (limit) bandBytes = limit > fixed ? std::min(bandBytes, (limit - fixed) / 2) : 0;
    const int bandRows = memory::streamBandRows(a.width, a.height, bandBytes);
    estimate.add(memory::referenceBand(a.width, bandRows, true, writerThreads));
    if (int refused =
            refuseOverLimit(a, estimate, describeRequest("reference", a.positional[0], a)))
        return refused;
    Frame environment;
    reference::Options options;
    options.width = a.width;
    options.height = a.height;
    options.samplesPerAxis = samplesPerAxis(a);
    options.threads = a.threads;
    // The compute path's rules (exact shapes, ray-differential footprint): reference.h.
    if (a.path == RenderPath::Compute) options = reference::computePathOptions(options);
    if (!scene->environment.image.empty()) {
        auto image = loadTextureImage(scene->environment.image, ColorRole::Color);
        if (!image) return fail(image.error().message);
        environment = textureToLinearFrame(*image);
        options.environment = &environment;
    }
    const bool bounds = options.positionTolerance > 0.0 || options.footprintBounds;
    auto writer = FrameStreamWriter::open(out, a.width, a.height, {true, bounds, bounds});
    if (!writer) return fail(writer.error().message);
    const auto start = Clock::now();
    // As writeCapture: a PNG's alpha is 1 (the EXR keeps the coverage).
    const bool png = std::filesystem::path(out).extension() == ".png" ||
                     std::filesystem::path(out).extension() == ".PNG";
    const Status rendered =
        reference::renderBands(*scene, options, bandRows, [&](int, Frame& band) {
            if (png)
                for (glm::vec4& pixel : band.rgba) pixel.a = 1.0f;
            return (*writer)->write(band);
        });
    if (!rendered) return fail(rendered.error().message);
    const double ms = elapsedMs(start);
    if (auto written = (*writer)->finish(); !written) return fail(written.error().message);
    std::printf(
        "reference %s: %dx%d, %d spp, %u threads, %.1f ms\nmemory: estimated peak %s (bands of "
        "%d rows)\nwrote %s\n",
        scene->path.c_str(), a.width, a.height, a.spp,
        a.threads ? unsigned(a.threads) : std::thread::hardware_concurrency(), ms,
        memory::formatBytes(estimate.total()).c_str(), bandRows, out.c_str());
    return 0;
}

int commandCompare(const Args& a) {
    if (a.positional.size() != 2)
        return fail("compare takes two images\n" + std::string(kUsage), kExitUsage);
    // Both images read whole, and the diff image of the first's size.
    memory::Estimate estimate = processEstimate(false);
    const uint64_t actualPixels = memory::imagePixels(a.positional[0]);
    estimate.add("image " + a.positional[0], actualPixels * memory::kReadFramePixelBytes);
    estimate.add("image " + a.positional[1],
                 memory::imagePixels(a.positional[1]) * memory::kReadFramePixelBytes);
    estimate.add("diff image", actualPixels * (memory::kFramePixelBytes + 4));
    if (int refused = refuseOverLimit(a, estimate,
                                      "compare of " + a.positional[0] + " and " + a.positional[1]))
        return refused;
    auto actual = readFrame(a.positional[0]);
    if (!actual) return fail(actual.error().message);
    auto expected = readFrame(a.positional[1]);
    if (!expected) return fail(expected.error().message);
    CompareOptions options;
    options.threshold = a.threshold / 255.0;
    options.acceptDiscontinuities = a.discontinuities;
    Frame diff;
    auto stats = compareFrames(*actual, *expected, options, &diff);
    if (!stats) return fail(stats.error().message);
    std::printf("%s\n", formatStats(*stats, options).c_str());
    const std::string diffPath =
        a.diff.empty()
            ? (std::filesystem::path(a.positional[0]).replace_extension("").string() + ".diff.png")
            : a.diff;
    if (auto written = writeFrame(diffPath, diff); !written) return fail(written.error().message);
    std::printf("diff image: %s\n", diffPath.c_str());
    return stats->failing == 0 ? 0 : kExitError;
}

// What exists after building the scene and its capture target, read from the device's object
// registry (every handle the engine owns registers itself), grouped by kind; transient objects
// (staging buffers) are listed as such.
}  // namespace texmap::cli
