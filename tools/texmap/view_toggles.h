// The viewer's feature toggles. Each is a --set override on every material that has the
// parameter, so a toggle is a scene reload (Renderer::reload rebuilds only the features whose
// inputs changed) and a value the scene cannot take is rejected like a bad scene file. A toggle
// the scene has no material for is not offered. A toggle that turns a scene value off (the bump)
// removes its override to turn it on again, so the scene's own value comes back exactly.
// (Wireframe is a renderer option, not a scene value: Viewer::toggleWireframe.)
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace texmap {

struct ToggleInfo {
    char key;           // the key in the window (upper case)
    const char* name;   // what it toggles
    std::string state;  // its value in the scene now, e.g. "trilinear"
};

class SceneToggles {
  public:
    // The toggles `scene` offers, with their current state.
    std::vector<ToggleInfo> available(const Scene& scene) const;
    // Changes the overrides for `key`; false if the scene has nothing `key` toggles.
    bool press(char key, const Scene& scene);
    // The overrides to load the scene with, after the command line's.
    std::vector<std::string> overrides() const;
    void clear() { overrides_.clear(); }

  private:
    bool bumpOff(const std::string& path) const { return overrides_.count(path + ".bump") > 0; }
    bool reflectionOff(const std::string& path) const {
        return overrides_.count(path + ".reflectance") > 0;
    }
    std::map<std::string, std::string> overrides_;  // "materials.floor.filter" -> "nearest"
};

}  // namespace texmap
