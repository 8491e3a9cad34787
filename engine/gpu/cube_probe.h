// Cube-map lookups in a compute shader (shaders/cube_probe.comp.glsl): textureLod of an RGBA32F
// cube (one level) at given directions, with a nearest or linear sampler, for the tests of face
// selection and seamless edge filtering against the CPU reference (reference/sampler.h).
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "device.h"
#include "resources.h"
#include "shaders.h"

namespace texmap {

class CubeProbe {
  public:
    static Result<std::unique_ptr<CubeProbe>> create(Context& ctx, ShaderCompiler& compiler);
    ~CubeProbe();
    // Level 0 of a cube `size` texels wide: faces +X, -X, +Y, -Y, +Z, -Z, each size x size
    // texels, rows from the top (t = 0), linear RGBA.
    Status setCube(uint32_t size, const std::vector<glm::vec4>& texels);
    // One lookup per direction (xyz), at LOD w.
    Result<std::vector<glm::vec4>> run(VkFilter filter, const std::vector<glm::vec4>& lookups);

  private:
    struct Impl;
    explicit CubeProbe(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace texmap
