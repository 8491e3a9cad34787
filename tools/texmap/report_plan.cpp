#include "report_plan.h"

#include <algorithm>
#include <filesystem>

namespace texmap::report {

namespace {

// What a point's error is measured against (README, "Error against run time"): the scene's fixed
// truth, plus the finest setting of a refining knob, or the point's own setting of a knob that
// chooses the picture; a precision sweep compares at the GPU's own samples.
ReferenceRequest truthFor(const SceneSource& scene, const Knob& knob, const KnobPoint& point,
                          const std::vector<KnobPoint>& all, int width, int height) {
    ReferenceRequest r;
    r.scenePath = scene.path;
    r.width = width;
    r.height = height;
    r.overrides = fixedTruthOverrides(scene);
    auto add = [&](const std::vector<std::string>& more) {
        r.overrides.insert(r.overrides.end(), more.begin(), more.end());
    };
    switch (knob.truth) {
        case Truth::Fixed:
            break;
        case Truth::Finest:
            add(all.back().overrides);
            break;
        case Truth::Own:
            add(point.overrides);
            break;
        case Truth::SameSamples:  // the GPU's own positions (gpuSampleOffsets)
            r.overrides = point.overrides;
            r.samplesPerAxis = point.samplesPerAxis;
            r.samplePhase = 0.5;
            r.mirroredPhase = false;
            break;
    }
    return r;
}

bool wanted(const PlanOptions& options, const Knob& knob) {
    return options.knobs.empty() ||
           std::find(options.knobs.begin(), options.knobs.end(), knob.name) != options.knobs.end();
}

}  // namespace

std::string requestId(const ReferenceRequest& r) {
    std::string id = r.scenePath + "|" + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     "|" + samplePatternName(r);
    for (const std::string& o : r.overrides) id += "|" + o;
    return id;
}

ReferenceRequest convergenceTwin(const ReferenceRequest& truth) {
    ReferenceRequest twin = truth;
    twin.samplesPerAxis = kConvergenceSamplesPerAxis;
    twin.samplePhase = kConvergenceSamplePhase;
    twin.mirroredPhase = kConvergenceMirroredPhase;
    return twin;
}

Result<std::vector<PlannedPoint>> planReport(const PlanOptions& options) {
    for (const std::string& name : options.knobs)
        if (!findKnob(name)) return makeError("no knob named \"" + name + "\" (see --list)");
    std::vector<PlannedPoint> plan;
    for (const std::string& path : options.scenes) {
        TEXMAP_TRY_ASSIGN(const SceneSource scene, readSceneSource(path));
        for (const Knob& knob : allKnobs()) {
            if (!wanted(options, knob)) continue;
            const std::vector<KnobPoint> all = knob.points(scene);
            std::vector<KnobPoint> points = all;
            if (options.shortRun && points.size() > 2) points = {all.front(), all.back()};
            for (const KnobPoint& p : points) {
                PlannedPoint planned;
                planned.index = int(plan.size());
                planned.scenePath = path;
                planned.sceneName = std::filesystem::path(path).stem().string();
                planned.knob = &knob;
                planned.point = p;
                planned.width = std::max(1, options.width / knob.sizeDivisor);
                planned.height = std::max(1, options.height / knob.sizeDivisor);
                planned.truth = truthFor(scene, knob, p, all, planned.width, planned.height);
                // A truth on the point's own sample positions judges the point's arithmetic, not
                // its distance from the picture (issue 26): only the precision sweeps want that.
                if (knob.truth != Truth::SameSamples &&
                    sharesSamplePositions(planned.truth, p.samplesPerAxis))
                    return makeError(planned.sceneName + ": " + knob.name + " = " + p.label +
                                     ": its truth (" + samplePatternName(planned.truth) +
                                     ") samples some of the point's own positions");
                // The convergence of the scene's own truth (the Fixed knobs' truth, the one the
                // plots draw): a Finest or Own truth differs from it only in the knob's setting,
                // and its k = 4 twin would cost as much as the truth (a minute for the finest
                // tessellation) to say nearly the same.
                planned.convergence = knob.truth == Truth::Fixed &&
                                      planned.truth.samplesPerAxis == kTruthSamplesPerAxis;
                plan.push_back(std::move(planned));
            }
        }
    }
    return plan;
}

}  // namespace texmap::report
