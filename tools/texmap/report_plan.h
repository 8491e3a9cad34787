// The points of `texmap bench report`: every knob each scene has, in a fixed order (so that
// shards of the same sweep agree on the numbering), each with the reference its error is
// measured against (report_knobs.h, Truth).
#pragma once

#include <string>
#include <vector>

#include "report_knobs.h"
#include "report_reference.h"

namespace texmap::report {

struct PlanOptions {
    std::vector<std::string> scenes;  // scene files
    std::vector<std::string> knobs;   // only these (empty: all)
    int width = 320, height = 180;
    bool shortRun = false;  // the first and last point of each knob only
};

struct PlannedPoint {
    int index = 0;  // in the whole sweep
    std::string scenePath, sceneName;
    const Knob* knob = nullptr;
    KnobPoint point;
    int width = 0, height = 0;
    ReferenceRequest truth;
    bool convergence = false;  // a Fixed knob's k = 8 truth: its k = 4 twin shows the convergence
};

// A reference request as a string that identifies it (equal requests, equal ids).
std::string requestId(const ReferenceRequest& r);
// The k = 4 twin of a truth request.
ReferenceRequest convergenceTwin(const ReferenceRequest& truth);

Result<std::vector<PlannedPoint>> planReport(const PlanOptions& options);

}  // namespace texmap::report
