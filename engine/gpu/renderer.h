// Renders a Scene on the GPU. From the scene it derives the features it uses (SceneFeatures) and
// creates only the pipelines, resources and shader variants those need; `built()` lists what it
// made and `leftOut()` what it did not, with the reason (printed by `texmap explain`).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/features.h"
#include "core/frame.h"
#include "core/scene.h"
#include "device.h"
#include "resources.h"
#include "shaders.h"

namespace texmap {

enum class BuiltKind {
    Buffer,
    Image2D,
    Image3D,
    CubeMap,
    NoiseTable,
    Sampler,
    Shader,
    GraphicsPipeline,
    ComputePipeline,
    TessellationPipeline
};
const char* builtKindName(BuiltKind kind);

struct BuiltItem {
    BuiltKind kind;
    std::string name;
    std::string detail;
};

struct LeftOutItem {
    std::string what;
    std::string why;
};

struct RenderOptions {
    int width = 1280;
    int height = 720;
    int samplesPerAxis = 1;  // k: render k*W x k*H and box-filter down (k*k samples per pixel)
};

struct RenderTimings {
    double gpuMs = 0;         // timestamps around the draws
    double readbackMs = 0;    // timestamps around the copy to the host buffer
    double submitWaitMs = 0;  // host: submit to fence signalled
};

class Renderer {
  public:
    static Result<std::unique_ptr<Renderer>> create(Context& ctx, ShaderCompiler& compiler,
                                                    const Scene& scene);
    ~Renderer();

    Result<Frame> render(const RenderOptions& options, RenderTimings* timings = nullptr);

    const SceneFeatures& features() const { return features_; }
    const std::vector<BuiltItem>& built() const { return built_; }
    std::vector<LeftOutItem> leftOut() const;
    bool hasBuilt(BuiltKind kind) const;

  private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    SceneFeatures features_;
    std::vector<BuiltItem> built_;
};

}  // namespace texmap
