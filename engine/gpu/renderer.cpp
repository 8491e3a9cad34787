#include "renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <set>
#include <utility>

#include "../../shaders/shared/gpu_types.h"
#include "features/environment.h"
#include "features/feature_keys.h"
#include "features/feature_table.h"
#include "features/material_textures.h"
#include "features/meshes.h"
#include "features/noise_bake.h"
#include "features/noise_tables.h"
#include "features/surfaces.h"
#include "gpu_timer.h"
#include "memory_barrier.h"
#include "projection.h"
#include "resources.h"
#include "vk_check.h"

namespace texmap {

namespace {

// The features in build and draw order, per render path: features/feature_table.h.

// What a reload needs to keep a built feature: its table entry and inputs key, what its creation
// published in the FeatureContext (restored for the features after it), and the shaders its
// pipelines were compiled from.
struct FeatureSlot {
    const FeatureInfo* info = nullptr;
    std::string key;
    bool kept = false;  // taken over from the previous build by a reload
    const GpuMeshes* meshes = nullptr;
    std::vector<MaterialBinding> bindings;
    std::optional<std::vector<std::vector<uint32_t>>> textureLevels;
    std::vector<FeatureContext::CompiledRecord> compiled;
};

// Whether every shader the feature's pipelines were built from compiles to what it did (the same
// cache key: the same text of every file it includes, stage, defines and aliases).
bool shadersUnchanged(const FeatureSlot& slot, const std::vector<PrecompiledShader>& compiled) {
    for (const FeatureContext::CompiledRecord& record : slot.compiled) {
        const PrecompiledShader* now = nullptr;
        for (const PrecompiledShader& p : compiled)
            if (p.source == record.source) now = &p;
        if (!now || now->shader.key != record.key) return false;
    }
    return true;
}

bool sameBindings(const SetDesc& a, const SetDesc& b) {
    if (a.bindings.size() != b.bindings.size()) return false;
    for (size_t i = 0; i < a.bindings.size(); ++i)
        if (a.bindings[i].binding != b.bindings[i].binding ||
            a.bindings[i].type != b.bindings[i].type ||
            a.bindings[i].stages != b.bindings[i].stages)
            return false;
    return true;
}

}  // namespace

struct Renderer::Impl {
    explicit Impl(FeatureContext c) : fc(std::move(c)) {}
    FeatureContext fc;
    std::vector<std::shared_ptr<RenderFeature>> features;  // shared: a reload may keep them
    std::vector<FeatureSlot> slots;                        // one per entry of features
    Buffer frameUniforms;
    SetDesc frameSet;
    PassLayout frameLayout;
    VkDescriptorSet frameDescriptors = VK_NULL_HANDLE;
    GpuTimer timer;  // marks: 0 before the draws, 1 after, 2 after the target's end work
};

Renderer::Renderer(Context& ctx, const Scene& scene, const RendererOptions& options)
    : ctx_(ctx), scene_(scene), options_(options) {}

Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(Context& ctx, ShaderCompiler& compiler,
                                                   const Scene& scene,
                                                   const RendererOptions& options) {
    for (const std::string& d : options.defects)
        if (!findDefect(d)) return makeError("unknown defect \"" + d + "\" (core/defects.h)");
    std::unique_ptr<Renderer> r(new Renderer(ctx, scene, options));
    r->registryMark_ = ctx.objects().mark();
    r->needs_ = deriveNeeds(r->scene_);
    r->features_ = deriveFeatures(r->scene_, r->needs_);
    TEXMAP_TRY_ASSIGN(r->impl_, r->buildImpl(compiler, nullptr));
    return r;
}

// Builds the needed features in order (taking over those of `previous` whose key is unchanged),
// set 0 from their bindings, their pipelines, and runs the new features' preparation work in one
// submission.
Result<std::unique_ptr<Renderer::Impl>> Renderer::buildImpl(ShaderCompiler& compiler,
                                                            Impl* previous) {
    auto next =
        std::make_unique<Impl>(FeatureContext{ctx_, compiler, scene_, needs_, features_, options_});
    next->fc.passStages = passStagesFor(scene_, options_);
    // Every set-0 binding and push constant range names the pass stages: a reload that changes
    // them keeps no feature.
    if (previous && previous->fc.passStages != next->fc.passStages) previous = nullptr;
    TEXMAP_TRY(createFeatures(*next, previous));
    TEXMAP_TRY(buildFrameSet(*next));
    for (size_t i = 0; i < next->features.size(); ++i)
        TEXMAP_TRY(buildFeaturePipelines(*next, i, next->slots[i].kept));
    TEXMAP_TRY_ASSIGN(next->timer, GpuTimer::create(ctx_, 3, "frame timestamps"));

    TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, ctx_.beginCommands());
    for (size_t i = 0; i < next->features.size(); ++i)
        if (!next->slots[i].kept) next->features[i]->recordPreparation(cmd, next->frameDescriptors);
    TEXMAP_TRY(ctx_.submitAndWait(cmd));
    return next;
}

Status Renderer::createFeatures(Impl& next, Impl* previous) {
    FeatureContext& fc = next.fc;
    for (const FeatureInfo* info : featureTable(options_.path)) {
        if (!info->whyNotNeeded(scene_, features_).empty()) continue;
        FeatureSlot slot{info, info->inputsKey ? info->inputsKey(scene_, needs_) : ""};
        size_t found = previous && info->inputsKey ? previous->slots.size() : 0;
        while (found > 0 && (previous->slots[found - 1].info != info ||
                             previous->slots[found - 1].key != slot.key))
            --found;
        if (found > 0) {  // kept: publish again what its creation published
            slot = previous->slots[found - 1];
            slot.kept = true;
            if (slot.meshes) fc.meshes = slot.meshes;
            fc.materialBindings.insert(fc.materialBindings.end(), slot.bindings.begin(),
                                       slot.bindings.end());
            if (slot.textureLevels) fc.textureLevels = *slot.textureLevels;
            fc.textureLevels.resize(std::max(fc.textureLevels.size(), scene_.materials.size()));
            next.features.push_back(previous->features[found - 1]);
            next.slots.push_back(std::move(slot));
            continue;
        }
        const GpuMeshes* meshesBefore = fc.meshes;
        const size_t bindingsBefore = fc.materialBindings.size();
        const auto levelsBefore = fc.textureLevels;
        TEXMAP_TRY_ASSIGN(std::unique_ptr<RenderFeature> feature, info->create(fc));
        if (fc.meshes != meshesBefore) slot.meshes = fc.meshes;
        slot.bindings.assign(fc.materialBindings.begin() + long(bindingsBefore),
                             fc.materialBindings.end());
        if (fc.textureLevels != levelsBefore) slot.textureLevels = fc.textureLevels;
        next.features.push_back(std::move(feature));
        next.slots.push_back(std::move(slot));
    }
    return Ok{};
}

Status Renderer::buildFrameSet(Impl& next) {
    TEXMAP_TRY_ASSIGN(next.frameUniforms,
                      createBuffer(ctx_, sizeof(gpu::FrameUniforms),
                                   VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame uniforms"));
    next.frameSet.bindings = {
        {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, next.fc.passStages}};
    for (const auto& f : next.features)
        for (const BindingDesc& b : f->frameBindings()) next.frameSet.bindings.push_back(b);
    TEXMAP_TRY_ASSIGN(
        next.frameLayout,
        PassLayout::create(
            ctx_, {"frame", {next.frameSet}, sizeof(gpu::ObjectConstants), next.fc.passStages}));
    TEXMAP_TRY_ASSIGN(next.frameDescriptors, next.frameLayout.allocate(0));
    DescriptorWriter writer;
    writer.buffer(next.frameDescriptors, gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                  next.frameUniforms.buffer);
    for (const auto& f : next.features) f->writeFrameBindings(writer, next.frameDescriptors);
    writer.update(ctx_.device());
    return Ok{};
}

// `reuse`: the feature keeps its pipelines and the records of their shaders.
Status Renderer::buildFeaturePipelines(Impl& impl, size_t index, bool reuse) {
    FeatureSlot& slot = impl.slots[index];
    FeatureContext& fc = impl.fc;
    if (reuse) {
        fc.compiled.insert(fc.compiled.end(), slot.compiled.begin(), slot.compiled.end());
        return Ok{};
    }
    const size_t before = fc.compiled.size();
    TEXMAP_TRY(impl.features[index]->buildPipelines(fc, impl.frameSet));
    slot.compiled.assign(fc.compiled.begin() + long(before), fc.compiled.end());
    return Ok{};
}

// Two phases, so that a shader that no longer compiles leaves every pipeline as it was: first
// every source the pipelines were built from is compiled again (a failure returns here, naming
// the file and line), then the features whose shaders changed rebuild their pipelines from those
// results.
Status Renderer::rebuildPipelines() {
    TEXMAP_TRY_ASSIGN(std::vector<PrecompiledShader> compiled,
                      compileShaders(impl_->fc.compiler, shaderSources()));
    return rebuildPipelines(compiled);
}

std::vector<ShaderSource> Renderer::shaderSources() const {
    std::vector<ShaderSource> sources;
    for (const auto& record : impl_->fc.compiled) sources.push_back(record.source);
    return sources;
}

Result<std::vector<PrecompiledShader>> Renderer::compileShaders(
    ShaderCompiler& compiler, const std::vector<ShaderSource>& sources) {
    std::vector<PrecompiledShader> out;
    for (const ShaderSource& source : sources) {
        bool done = false;
        for (const PrecompiledShader& p : out) done = done || p.source == source;
        if (done) continue;
        TEXMAP_TRY_ASSIGN(CompiledShader shader, compiler.compile(source));
        out.push_back({source, std::move(shader)});
    }
    return out;
}

Status Renderer::rebuildPipelines(const std::vector<PrecompiledShader>& compiled) {
    TEXMAP_VK(vkDeviceWaitIdle(ctx_.device()));
    impl_->fc.compiled.clear();
    impl_->fc.precompiled = &compiled;
    Status status = Ok{};
    for (size_t i = 0; i < impl_->features.size() && status; ++i)
        status = buildFeaturePipelines(*impl_, i, shadersUnchanged(impl_->slots[i], compiled));
    impl_->fc.precompiled = nullptr;
    return status;
}

Result<ReloadReport> Renderer::reload(const Scene& scene) {
    Scene incoming = scene;
    reuseEqualMeshes(scene_, incoming);
    TEXMAP_VK(vkDeviceWaitIdle(ctx_.device()));
    // The kept features point at scene_ (the same object, now with the new contents; their keys
    // say that what they read is unchanged). On an error the previous contents come back.
    Scene previousScene = std::exchange(scene_, std::move(incoming));
    SceneNeeds previousNeeds = std::exchange(needs_, deriveNeeds(scene_));
    SceneFeatures previousFeatures = std::exchange(features_, deriveFeatures(scene_, needs_));
    ShaderCompiler& compiler = impl_->fc.compiler;
    auto built = buildImpl(compiler, impl_.get());
    if (built && !sameBindings((*built)->frameSet, impl_->frameSet))
        built = buildImpl(compiler, nullptr);
    if (!built) {
        scene_ = std::move(previousScene);
        needs_ = std::move(previousNeeds);
        features_ = std::move(previousFeatures);
        return built.error();
    }
    ReloadReport report;
    for (const FeatureSlot& slot : (*built)->slots)
        (slot.kept ? report.kept : report.rebuilt).push_back(slot.info->name);
    impl_ = std::move(built).value();  // frees the previous build's features that were not kept
    return report;
}

void Renderer::writeFrameUniforms(const Camera& cam, VkExtent2D extent) {
    const double aspect = double(extent.width) / double(extent.height);
    const double tanHalf = std::tan(glm::radians(cam.fovYDegrees) * 0.5);
    const glm::dmat4 view = glm::lookAt(cam.position, cam.target, cam.up);
    const glm::dmat4 projection =
        reversedZPerspective(glm::radians(cam.fovYDegrees), aspect, cam.nearPlane, cam.farPlane);
    const glm::dvec3 forward = glm::normalize(cam.target - cam.position);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, cam.up));
    const glm::dvec3 up = glm::cross(right, forward);

    gpu::FrameUniforms f{};
    f.projection = glm::mat4(projection);
    f.cameraForward = glm::vec4(glm::vec3(forward), 0.0f);
    f.cameraRight = glm::vec4(glm::vec3(right * tanHalf * aspect), 0.0f);
    f.cameraUp = glm::vec4(glm::vec3(up * tanHalf), 0.0f);
    f.viewport = glm::vec4(float(extent.width), float(extent.height), 0.0f, 0.0f);
    f.ambient = glm::vec4(glm::vec3(scene_.ambient), 0.0f);
    f.background = glm::vec4(glm::vec3(scene_.environment.color), 1.0f);
    f.environment = glm::vec4(float(scene_.environment.intensity), 0.0f, 0.0f, 0.0f);
    f.counts = glm::uvec4(uint32_t(scene_.lights.size()), 0, 0, 0);
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
        const Light& l = scene_.lights[i];
        const uint32_t kind =
            l.kind == LightKind::Point ? gpu::kLightPoint : gpu::kLightDirectional;
        // Lighting is done in view space; transform in double.
        const glm::dvec3 v = l.kind == LightKind::Point
                                 ? glm::dvec3(view * glm::dvec4(l.vector, 1.0))
                                 : glm::dmat3(view) * l.vector;
        f.lights[i].vector = glm::vec4(glm::vec3(v), float(kind));
        f.lights[i].radiance = glm::vec4(glm::vec3(l.radiance), 0.0f);
    }
    std::memcpy(impl_->frameUniforms.mapped, &f, sizeof f);
}

namespace {

// Dynamic rendering into the target: colour cleared to the background (alpha 0: not covered),
// depth cleared to 0 (reversed-Z: the far end).
void beginPass(VkCommandBuffer cmd, RenderTarget& target, const glm::dvec3& background) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.colorView();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {
        {float(background.r), float(background.g), float(background.b), 0.0f}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depthView();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {0.0f, 0};
    const VkExtent2D extent = target.extent();
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace

Status Renderer::render(const FrameInputs& inputs, RenderTarget& target, RenderTimings* timings) {
    if (target.colorFormat() != options_.colorFormat)
        return makeError("render target format " + std::string(formatName(target.colorFormat())) +
                         " differs from the pipelines' " + formatName(options_.colorFormat));
    const VkExtent2D extent = target.extent();
    writeFrameUniforms(inputs.camera, extent);
    const Camera& cam = inputs.camera;
    const glm::dmat4 view = glm::lookAt(cam.position, cam.target, cam.up);
    for (const auto& f : impl_->features)
        TEXMAP_TRY(f->prepareFrame({&cam, view, extent, impl_->frameDescriptors}));
    TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, ctx_.beginCommands());
    // Timestamps only where the caller reads them: on lavapipe 22.3 a frame's three marks, their
    // reset and read cost 0.07-0.1 ms, a fifth of a textured cube's frame at 800x600 (README,
    // "Frames against glmark2").
    GpuTimer* timer = timings ? &impl_->timer : nullptr;
    if (timer) timer->reset(cmd);
    target.recordBegin(cmd);
    if (timer) timer->mark(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    if (options_.path == RenderPath::Compute) {
        // The compute path's bands (features/render_feature.h) with set 0 bound for compute;
        // then the frame image they shaded made visible to the pass (the compute output).
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                                impl_->frameLayout.pipelineLayout(), 0, 1, &impl_->frameDescriptors,
                                0, nullptr);
        for (const ComputeBand& band : computeBands(extent))
            for (const auto& f : impl_->features) f->recordCompute({cmd, extent, band});
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
    }
    beginPass(cmd, target, scene_.environment.color);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                            impl_->frameLayout.pipelineLayout(), 0, 1, &impl_->frameDescriptors, 0,
                            nullptr);
    const DrawContext dc{cmd, view, impl_->fc.passStages, cam.nearPlane};
    for (const auto& f : impl_->features) f->recordDraws(dc);
    vkCmdEndRendering(cmd);
    if (timer) timer->mark(cmd, 1);
    target.recordEnd(cmd, timer);

    const auto start = std::chrono::steady_clock::now();
    TEXMAP_TRY(ctx_.submitAndWait(cmd, target.waitSemaphore(),
                                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  target.signalSemaphore()));
    const auto end = std::chrono::steady_clock::now();
    if (timings) {
        TEXMAP_TRY(timer->read());
        timings->gpuMs = timer->ms(0, 1);
        timings->readbackMs = timer->ms(1, 2);
        timings->submitWaitMs = std::chrono::duration<double, std::milli>(end - start).count();
    }
    return Ok{};
}

std::vector<RegisteredObject> Renderer::objects() const {
    return ctx_.objects().since(registryMark_);
}

const std::vector<FeatureContext::CompiledRecord>& Renderer::shaders() const {
    return impl_->fc.compiled;
}

std::vector<std::string> Renderer::shaderFiles() const {
    std::set<std::string> files;
    for (const auto& s : impl_->fc.compiled) files.insert(s.files.begin(), s.files.end());
    return {files.begin(), files.end()};
}

std::vector<std::string> Renderer::featureNames() const {
    std::vector<std::string> names;
    for (const FeatureSlot& slot : impl_->slots) names.push_back(slot.info->name);
    return names;
}

std::vector<std::string> Renderer::passes() const {
    std::vector<std::string> out;
    for (const auto& f : impl_->features)
        for (std::string& p : f->passes()) out.push_back(std::move(p));
    return out;
}

std::vector<LeftOutItem> Renderer::leftOut() const {
    std::vector<LeftOutItem> out;
    for (const FeatureInfo* info : featureTable(options_.path)) {
        const std::string why = info->whyNotNeeded(scene_, features_);
        if (!why.empty()) out.push_back({info->builds, why});
    }
    for (const MaterialKind* kind : allMaterialKinds()) {
        const std::string name(kind->name());
        if (!features_.surfaceVariants.count(name))
            out.push_back({std::string(options_.path == RenderPath::Compute ? "shade" : "surface") +
                               " pipeline and shader for material kind \"" + name + "\"",
                           "no object uses it"});
    }
    return out;
}

}  // namespace texmap
