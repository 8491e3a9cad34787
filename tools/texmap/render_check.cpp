#include "render_check.h"

#include <cstdio>

#include "core/compare.h"

#include "report_error.h"
#include "report_knobs.h"
#include "report_plan.h"
#include "report_reference.h"

namespace texmap::cli {

namespace {

// Why the check's error is or is not a distance from the picture (report_error.h,
// resolvedAgainst).
std::string resolutionNote(const report::ReferenceRequest& request, int samplesPerAxis,
                           const report::ErrorStats& error, const report::ErrorStats& own) {
    char text[256];
    if (report::sharesSamplePositions(request, samplesPerAxis))
        return "unresolved: the frame samples some of the reference's own positions, so the "
               "error is their arithmetic, not the frame's distance from the picture";
    if (!report::resolvedAgainst(error.rmse, own.rmse)) {
        std::snprintf(text, sizeof text,
                      "unresolved: the RMSE is under %gx the reference's own error, so the frame "
                      "may be as close to the picture as the reference is",
                      report::kResolvedFactor);
        return text;
    }
    std::snprintf(text, sizeof text, "resolved: the RMSE is at least %gx the reference's own",
                  report::kResolvedFactor);
    return text;
}

}  // namespace

int printRenderCheck(const Args& a, const Frame& frame) {
    auto source = report::readSceneSource(a.positional[0]);
    if (!source) return fail(source.error().message);
    report::ReferenceRequest request;
    request.scenePath = a.positional[0];
    request.overrides = a.overrides;
    for (const std::string& o : report::fixedTruthOverrides(*source))
        request.overrides.push_back(o);
    request.width = frame.width;
    request.height = frame.height;
    const report::ReferenceRequest twin = report::convergenceTwin(request);
    report::ReferenceCache cache(report::defaultReferenceCacheDir());
    const bool cached = cache.contains(request) && cache.contains(twin);
    if (!cached)
        std::printf(
            "check: rendering the CPU reference (%dx%d, %d x %d samples per pixel, and %d x %d "
            "of them for its own error; both are cached for the next run)...\n",
            frame.width, frame.height, request.samplesPerAxis, request.samplesPerAxis,
            twin.samplesPerAxis, twin.samplesPerAxis);
    std::fflush(stdout);
    auto reference = cache.get(request);
    if (!reference) return fail("--check: " + reference.error().message);
    auto half = cache.get(twin);
    if (!half) return fail("--check: " + half.error().message);
    auto error = report::frameError(frame, reference->frame);
    if (!error) return fail("--check: " + error.error().message);
    auto own = report::frameError(half->frame, reference->frame);
    if (!own) return fail("--check: " + own.error().message);
    std::printf(
        "check: RMSE %.3f/255, p99.9 %.2f/255, max %.2f/255, NaN pixels %zu (sRGB-encoded, "
        "against the CPU reference at %d spp, %s %.1f s)\n",
        error->rmse, error->p999, error->max, error->nanPixels,
        request.samplesPerAxis * request.samplesPerAxis,
        reference->fromCache ? "from the cache; it took" : "rendered in",
        reference->renderMs / 1000.0);
    std::printf(
        "check: the reference's own error RMSE %.3f/255, max %.2f/255 (%s against %s); %s\n",
        own->rmse, own->max, report::samplePatternName(twin).c_str(),
        report::samplePatternName(request).c_str(),
        resolutionNote(request, samplesPerAxis(a), *error, *own).c_str());
    // The point-value layer (docs/tolerances-point-values.md): the mean signed error per channel
    // and the RMSE against the reference's own value over the covered pixels. No bounds: the
    // truth averages k x k samples (a frame at fewer differs from it by its own aliasing, which
    // the sRGB encoding does not average to zero) and has no intervals; `texmap compare` against
    // `texmap reference` and the scene tests state them.
    auto compared = compareFrames(frame, reference->frame, CompareOptions{});
    if (!compared) return fail("--check: " + compared.error().message);
    const PointValueStats& p = compared->point;
    std::printf(
        "check: point values over %zu covered pixels: mean signed R %+.3f G %+.3f B %+.3f, "
        "RMSE %.3f (/255 encoded; no bounds against the truth: see `texmap compare`)\n",
        p.pixels, 255.0 * p.meanSigned[0], 255.0 * p.meanSigned[1], 255.0 * p.meanSigned[2],
        255.0 * p.rmse);
    return 0;
}

}  // namespace texmap::cli
