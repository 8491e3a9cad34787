// Where a sabotage's failing pixels lie, for defects whose pixels no bound rule widens (lighting,
// geometry, a material's precision): the objects the defect changes. A defect must be caught on
// the objects it breaks, and nowhere else (tests/sabotage_test.cpp).
#pragma once

#include <algorithm>
#include <set>
#include <vector>

#include "core/frame.h"
#include "core/scene.h"
#include "reference/reference.h"

namespace texmap::test {

// The failing pixels of a comparison (its diff image marks them pure red, core/compare.h) split
// by whether the reference sees one of `objects` (indices into scene.objects) at the centre of the
// pixel or of one of its 8 neighbours: the pixel's 3x3 neighbourhood, so that a silhouette moved
// by the defect (a crack, a shifted edge) still counts as the object's.
struct RegionFailures {
    size_t inside = 0, outside = 0;
};

inline bool failingInDiff(const glm::vec4& d) {
    return d.r == 1.0f && d.g == 0.0f && d.b == 0.0f;
}

inline RegionFailures failuresOnObjects(const Scene& scene, const Frame& diff,
                                        const std::set<uint32_t>& objects) {
    RegionFailures out;
    auto tracer = reference::Tracer::create(scene);
    if (!tracer || diff.rgba.empty()) return out;
    const int w = diff.width, h = diff.height;
    std::vector<uint8_t> onObject(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const reference::Sample s = tracer->trace(x + 0.5, y + 0.5, w, h);
            onObject[size_t(y) * w + x] = s.hit && objects.count(s.object) ? 1 : 0;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!failingInDiff(diff.at(x, y))) continue;
            bool near = false;
            for (int dy = -1; dy <= 1 && !near; ++dy)
                for (int dx = -1; dx <= 1 && !near; ++dx) {
                    const int qx = std::clamp(x + dx, 0, w - 1), qy = std::clamp(y + dy, 0, h - 1);
                    near = onObject[size_t(qy) * w + qx] != 0;
                }
            ++(near ? out.inside : out.outside);
        }
    return out;
}

}  // namespace texmap::test
