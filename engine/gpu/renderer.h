// Renders a Scene on the GPU. The renderer is a list of render features (features/*.h), each of
// which says whether the scene needs it and builds only then; the renderer keeps their order,
// assembles set 0 from their bindings, and records one submission per frame into any RenderTarget
// with the camera it is given. Everything it creates is in the device's object registry
// (object_registry.h), which `texmap explain` prints beside leftOut().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/features.h"
#include "core/scene.h"
#include "device.h"
#include "features/render_feature.h"
#include "render_target.h"
#include "shaders.h"

namespace texmap {

struct LeftOutItem {
    std::string what;
    std::string why;
};

struct RenderTimings {
    double gpuMs = 0;         // timestamps around the draws
    double readbackMs = 0;    // timestamps around the target's end work (the read-back copy)
    double submitWaitMs = 0;  // host: submit to fence signalled
};

// What a scene reload rebuilt and what it kept (FeatureInfo::name of each feature).
struct ReloadReport {
    std::vector<std::string> rebuilt, kept;
};

// What a frame is drawn with, besides the scene: the camera (the scene's, or the viewer's orbit).
struct FrameInputs {
    Camera camera;
};

class Renderer {
  public:
    static Result<std::unique_ptr<Renderer>> create(Context& ctx, ShaderCompiler& compiler,
                                                    const Scene& scene,
                                                    const RendererOptions& options = {});
    ~Renderer();

    // One submission: the features' draws into `target`, then the target's own end work.
    // `timings` null: no timestamps are written (they cost lavapipe 0.07-0.1 ms a frame).
    Status render(const FrameInputs& inputs, RenderTarget& target,
                  RenderTimings* timings = nullptr);
    // Recompiles every pipeline's shaders and swaps the pipelines of the features whose shaders
    // changed (after the device is idle). On an error the old pipelines stay in use and the error
    // names the file and line.
    Status rebuildPipelines();
    // The same in steps, so that glslang runs off the render thread (hot reload):
    // shaderSources() lists what the pipelines were compiled from (on the render thread);
    // compileShaders() compiles them on any thread (it touches no Vulkan object; an error names
    // the file and line); rebuildPipelines(compiled), between frames, rebuilds the pipelines of
    // the features whose shaders changed from those results, compiling nothing that they hold.
    std::vector<ShaderSource> shaderSources() const;
    static Result<std::vector<PrecompiledShader>> compileShaders(
        ShaderCompiler& compiler, const std::vector<ShaderSource>& sources);
    Status rebuildPipelines(const std::vector<PrecompiledShader>& compiled);
    // Replaces the scene (an edited scene file). A feature whose inputs key (FeatureInfo::
    // inputsKey) is unchanged is kept with its resources, pipelines and products; the others are
    // rebuilt, and set 0 is assembled again. If set 0's bindings change, everything is rebuilt
    // (the kept pipelines' layouts would no longer match). On an error the renderer is unchanged.
    Result<ReloadReport> reload(const Scene& scene);

    Context& context() { return ctx_; }
    const Scene& scene() const { return scene_; }
    const RendererOptions& options() const { return options_; }
    const SceneFeatures& features() const { return features_; }
    // Registry entries from this renderer's creation on (and whatever was created after it,
    // such as a capture target).
    std::vector<RegisteredObject> objects() const;
    // The shaders its pipelines were compiled from, in order, with the source files each reads.
    const std::vector<FeatureContext::CompiledRecord>& shaders() const;
    std::vector<std::string> shaderFiles() const;
    std::vector<LeftOutItem> leftOut() const;
    // The passes the features record each frame, in order (the compute path names its own).
    std::vector<std::string> passes() const;
    // The features built for the scene, in order (FeatureInfo::name).
    std::vector<std::string> featureNames() const;

  private:
    struct Impl;
    Renderer(Context& ctx, const Scene& scene, const RendererOptions& options);
    // A build of the features, set 0, the pipelines and the preparation work; a reload passes
    // the previous build, whose features with unchanged keys it takes over.
    Result<std::unique_ptr<Impl>> buildImpl(ShaderCompiler& compiler, Impl* previous);
    Status createFeatures(Impl& next, Impl* previous);
    Status buildFrameSet(Impl& next);
    Status buildFeaturePipelines(Impl& impl, size_t index, bool reuse);
    void writeFrameUniforms(const Camera& camera, VkExtent2D extent);

    Context& ctx_;
    Scene scene_;
    RendererOptions options_;
    SceneNeeds needs_;
    SceneFeatures features_;
    uint64_t registryMark_ = 0;
    std::unique_ptr<Impl> impl_;
};

}  // namespace texmap
