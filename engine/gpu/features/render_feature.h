// A render feature is one concern of the renderer in its own file pair: it says whether the scene
// needs it (and why not, for `texmap explain`), builds its resources and its set-0 bindings, builds
// its pipelines (again on a shader reload), records its preparation work (bakes) and its draws.
// It owns its handles. The renderer (renderer.cpp) keeps the order, assembles set 0 from the
// features' bindings, and records one submission per frame. Adding a feature: a file pair here and
// one line in the renderer's table.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "../descriptor_writer.h"
#include "../device.h"
#include "../pass_layout.h"
#include "../render_path.h"
#include "../shaders.h"
#include "core/features.h"
#include "core/scene.h"

namespace texmap {

// Every pass sees the same push constants (gpu::ObjectConstants) and set 0, in these stages; the
// set-0 layouts of all passes are identically defined, so set 0 is bound once per frame.
constexpr VkShaderStageFlags kAllPassStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
// The tessellation stages of the displacement variant read the object's constants, the frame,
// the materials and the noise tables too. They join those stage masks only in a scene that
// tessellates (FeatureContext::passStages): lavapipe 22.3 does per-draw work for every stage a
// layout names, and the viewer's soak grew 2.6-3.5 MiB instead of under 1 with them always on.
constexpr VkShaderStageFlags kTessellationStages =
    VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT | VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;

struct RendererOptions {
    // The colour target's format the pipelines are built for (a swapchain's, or RGBA32F for
    // read-back and comparison).
    VkFormat colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;  // reversed-Z (projection.h)
    DefectSet defects;                            // GPU-side sabotage, tests only
    // Rasterized, or ray-cast in compute shaders (render_path.h); the renderer's feature table
    // has an entry list per path (features/feature_table.h).
    RenderPath path = RenderPath::Raster;
    // Draw every mesh as a triangle soup: three vertices per triangle and no index buffer
    // (vkCmdDraw), the same vertex data in the same order as the indexed draw (`texmap render
    // --soup`; the meshes feature builds the buffers).
    bool soup = false;
    // Draw the surfaces as lines (VK_POLYGON_MODE_LINE, the device's fillModeNonSolid): their
    // triangles' edges, shaded as the filled surface would be there (`texmap render
    // --wireframe`, the viewer's W key). Raster path only.
    bool wireframe = false;
};

// A descriptor one feature provides for a material's own set (set 1): a texture, or a baked field.
struct MaterialBinding {
    size_t material = 0;
    BindingDesc desc;
    VkImageView view = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
};

struct GpuMeshes;
struct WavefrontBuffers;
struct DisplacedMeshes;

// A shader compiled ahead of a pipeline rebuild (hot reload compiles off the render thread; the
// rebuild then only looks its sources up).
struct PrecompiledShader {
    ShaderSource source;  // as the pipelines compile it, defects' defines included
    CompiledShader shader;
};

// What the features share while they are built, in the renderer's order: the scene, what its
// materials need, and the products of the features built before (named, not found by search).
struct FeatureContext {
    Context& ctx;
    ShaderCompiler& compiler;
    const Scene& scene;
    const SceneNeeds& needs;
    const SceneFeatures& features;
    const RendererOptions& options;
    // The stages of the push constants and the shared set-0 bindings (passStagesFor).
    VkShaderStageFlags passStages = kAllPassStages;

    const GpuMeshes* meshes = nullptr;                 // meshes feature
    std::vector<MaterialBinding> materialBindings;     // material textures and noise bake
    std::vector<std::vector<uint32_t>> textureLevels;  // per material: mip levels per texture
    const WavefrontBuffers* wavefront = nullptr;       // ray cast (compute path)
    const DisplacedMeshes* displaced = nullptr;        // displacement (compute refinement)

    // Compiles with the defects' shader defines; records the source files (the viewer watches
    // them) and the cache state (explain prints it). A source found in `precompiled` is taken
    // from there instead of being compiled.
    Result<std::vector<uint32_t>> compile(ShaderSource source, const std::string& label);
    const std::vector<PrecompiledShader>* precompiled = nullptr;
    struct CompiledRecord {
        ShaderSource source;  // as compiled, defects' defines included
        std::string label;
        ShaderStage stage;
        size_t bytes = 0;
        bool fromCache = false;
        std::vector<std::string> files;
        std::string key;  // CompiledShader::key: what the SPIR-V was made from
    };
    std::vector<CompiledRecord> compiled;
};

// What a feature records its draws with.
struct DrawContext {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    glm::dmat4 view{1.0};  // world to view space, in double (camera-relative drawing)
    VkShaderStageFlags passStages = kAllPassStages;  // FeatureContext::passStages
    double nearPlane = 0.0;  // the camera's (view-space depth); 0: unknown, nothing is culled
};

// kAllPassStages, plus kTessellationStages where a used material displaces in the tessellation
// stages (raster path).
VkShaderStageFlags passStagesFor(const Scene& scene, const RendererOptions& options);

// What a feature prepares a frame with before its commands are recorded: per-frame host data
// (the previous frame's submission has completed) and resources that follow the target's size.
// Set 0 is not bound yet, so a feature may rewrite its own bindings in it.
struct FrameContext {
    const Camera* camera = nullptr;
    glm::dmat4 view{1.0};
    VkExtent2D extent{};
    VkDescriptorSet frameSet = VK_NULL_HANDLE;
};

// The compute path's frame goes in bands of rows, so that its per-ray buffers hold one band
// (at most kComputeBandPixels rays) whatever the target's size.
inline constexpr uint32_t kComputeBandPixels = 1u << 18;
struct ComputeBand {
    uint32_t firstRow = 0, rows = 0;
};
// Bands of max(1, kComputeBandPixels / width) rows covering the extent, top to bottom.
std::vector<ComputeBand> computeBands(VkExtent2D extent);

// What a feature records one band's compute work with (before the rendering pass, set 0 bound
// for compute).
struct ComputeContext {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkExtent2D extent{};
    ComputeBand band;
};

class RenderFeature {
  public:
    virtual ~RenderFeature() = default;
    // Its bindings in set 0 (the renderer assembles the set from every feature's), and their
    // descriptors.
    virtual std::vector<BindingDesc> frameBindings() const { return {}; }
    virtual void writeFrameBindings(DescriptorWriter&, VkDescriptorSet) const {}
    // Its pipelines; called after every feature is built, and again when shaders change.
    // `frameSet` describes set 0 for the feature's own pipeline layouts.
    virtual Status buildPipelines(FeatureContext&, const SetDesc& /*frameSet*/) { return Ok{}; }
    // Work before the first frame (bakes), in the renderer's one preparation submission, with
    // set 0 bound for compute.
    virtual void recordPreparation(VkCommandBuffer, VkDescriptorSet /*frameSet*/) {}
    // Draws inside the frame's rendering pass, set 0 bound.
    virtual void recordDraws(const DrawContext&) {}
    // The compute path: per-frame data before recording, and each band's compute work.
    virtual Status prepareFrame(const FrameContext&) { return Ok{}; }
    virtual void recordCompute(const ComputeContext&) {}
    // The passes it records each frame, in order, for `texmap explain` (empty: none named).
    virtual std::vector<std::string> passes() const { return {}; }
};

// The entry of a feature in the renderer's table.
struct FeatureInfo {
    const char* name;
    const char* builds;  // what it makes: the subject of explain's "left out" line
    // Empty when the scene needs the feature; otherwise why not.
    std::string (*whyNotNeeded)(const Scene&, const SceneFeatures&);
    Result<std::unique_ptr<RenderFeature>> (*create)(FeatureContext&);
    // What of the scene the feature's build reads, as a key (features/feature_keys.h): a scene
    // reload (Renderer::reload) keeps the feature, with its resources, pipelines and products,
    // while its key is unchanged. Null: rebuilt on every reload.
    std::string (*inputsKey)(const Scene&, const SceneNeeds&) = nullptr;
};

}  // namespace texmap
