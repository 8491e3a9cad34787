// The quality knobs of `texmap bench report`: one table entry per knob (report_knobs.cpp). A knob
// finds its targets in the scene as written (its materials, by kind and settings, and its meshes),
// so a scene is swept only over the knobs it has, and turns them with `--set`-style overrides
// (core/scene.h, loadScene), the capture's samples per pixel, or a defect-like GPU option.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/defects.h"
#include "core/result.h"

namespace texmap::report {

// The scene file as written: what the knobs look at.
struct SceneSource {
    std::string path;
    std::string text;
    nlohmann::json document;
};
Result<SceneSource> readSceneSource(const std::string& path);

// What the error of a knob's points is measured against (the README's "truth" per knob).
enum class Truth {
    // The knob changes how the GPU approximates the same picture (filters, supersampling, the
    // footprint clamp, baking, the lookup): the scene's fixed truth, the knob's truth setting.
    Fixed,
    // The knob refines what is drawn (sphere rings and segments, octaves): the finest setting
    // swept (the last point).
    Finest,
    // The knob chooses between different pictures (Hermite or quintic weights): each point
    // against the truth of its own setting.
    Own,
    // Precision sweeps (distance from the origin): the reference at the GPU's own sample
    // positions (k = 1) with the point's own settings, so the error is arithmetic, not aliasing.
    SameSamples,
};
const char* truthName(Truth truth);

// One point of a knob, as it changes the scene and the capture.
struct KnobPoint {
    std::string label;  // "trilinear", "16 spp", "64 x 128"
    std::string group;  // a sub-series ("naive", "rebased"), else empty
    double x = 0;       // the knob's numeric value where it has one (samples, rings, distance)
    std::vector<std::string> overrides;  // --set strings
    int samplesPerAxis = 1;
    DefectSet defects;  // defect-like GPU options (core/defects.h)
};

struct Knob {
    const char* name;  // the series name in the CSV and the plots
    const char* what;  // one line for the README and --list
    Truth truth;
    // The points for this scene, coarse to fine; empty when the scene lacks the knob.
    std::vector<KnobPoint> (*points)(const SceneSource& scene);
    // Truth::Fixed: the overrides that define the truth of this scene for this knob.
    std::vector<std::string> (*truthOverrides)(const SceneSource& scene) = nullptr;
    int sizeDivisor = 1;  // measured at 1/divisor of the report's size per axis (anisotropy)
};

// The table, in sweep order.
const std::vector<Knob>& allKnobs();
const Knob* findKnob(const std::string& name);

// The scene's fixed truth: the truth overrides of every Fixed knob the scene has.
std::vector<std::string> fixedTruthOverrides(const SceneSource& scene);

// Targets the knobs use (the --set key prefixes of what a knob turns).
// Materials used by some object whose kind is in `kinds` (empty: every kind): "materials.NAME" or
// "objects.I.material", with their JSON.
struct MaterialTarget {
    std::string key;
    const nlohmann::json* json = nullptr;
};
std::vector<MaterialTarget> usedMaterials(const SceneSource& scene,
                                          const std::vector<std::string>& kinds);
// "key.suffix=value" for every target.
std::vector<std::string> setOnAll(const std::vector<MaterialTarget>& targets,
                                  const std::string& suffix, const std::string& value);

}  // namespace texmap::report
