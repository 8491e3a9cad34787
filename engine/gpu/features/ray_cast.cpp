#include "ray_cast.h"

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "../../../shaders/shared/gpu_types.h"
#include "../memory_barrier.h"
#include "../pipelines.h"
#include "../ray_geometry.h"
#include "../resources.h"

namespace texmap {

std::vector<uint32_t> shadeQueueOfMaterial(const Scene& scene, const SceneNeeds& needs) {
    // (kind, variant, shading variant, the material itself when it has a set 1, else none)
    using Key = std::tuple<std::string, uint32_t, uint32_t, size_t>;
    constexpr size_t kSharedSet = ~size_t(0);
    std::map<Key, std::vector<size_t>> passes;
    for (size_t i = 0; i < needs.used.size(); ++i) {
        if (!needs.used[i]) continue;
        const MaterialDesc& m = scene.materials[i];
        const MaterialNeeds& n = needs.materials[i];
        const bool ownSet = !n.textures.empty() || n.bakedField.has_value();
        passes[{m.kind, findMaterialKind(m.kind)->variant(m), shadingVariant(m.surface),
                ownSet ? i : kSharedSet}]
            .push_back(i);
    }
    std::vector<uint32_t> queues(needs.used.size(), gpu::kMissQueue);
    uint32_t next = gpu::kMissQueue + 1;
    for (const auto& [key, materials] : passes) {
        for (size_t i : materials) queues[i] = next;
        ++next;
    }
    return queues;
}

std::string computePathRefusal(const Scene& scene, const RendererOptions& options) {
    for (const SceneObject& o : scene.objects)
        if (o.material < scene.materials.size() &&
            scene.materials[o.material].surface.displacement.enabled)
            return "material \"" + scene.materials[o.material].name +
                   "\" displaces its surface, and the compute path ray-casts the base meshes "
                   "(their BVHs are built on the host before any refinement): use the raster path";
    if (hasDefect(options.defects, "seam-raw-derivative"))
        return "the seam-raw-derivative defect takes fragment derivatives (dFdx), which a compute "
               "shader does not have";
    return "";
}

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

class RayCastFeature final : public RenderFeature {
  public:
    Context* ctx = nullptr;
    std::unique_ptr<RayGeometry> geometry;
    Buffer rayFrame, hits, queues, counts;
    std::vector<gpu::ShadeQueueCount> emptyCounts;  // every queue empty, y = z = 1
    WavefrontBuffers published;
    Image frameImage;
    PassLayout layout;
    UniquePipeline pipeline;

    std::vector<BindingDesc> frameBindings() const override {
        std::vector<BindingDesc> b = RayGeometry::bindings(kCompute);
        const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        b.push_back({gpu::kBindingRayFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kCompute});
        b.push_back({gpu::kBindingHitRecords, storage, kCompute});
        b.push_back({gpu::kBindingShadeQueues, storage, kCompute});
        b.push_back({gpu::kBindingShadeQueueCounts, storage, kCompute});
        // The compute output pass reads it in its fragment stage.
        b.push_back({gpu::kBindingComputeFrame, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                     kCompute | VK_SHADER_STAGE_FRAGMENT_BIT});
        return b;
    }
    void writeFrameBindings(DescriptorWriter& w, VkDescriptorSet set) const override {
        const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        geometry->write(w, set);
        w.buffer(set, gpu::kBindingRayFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, rayFrame.buffer);
        w.buffer(set, gpu::kBindingHitRecords, storage, hits.buffer);
        w.buffer(set, gpu::kBindingShadeQueues, storage, queues.buffer);
        w.buffer(set, gpu::kBindingShadeQueueCounts, storage, counts.buffer);
        w.storageImage(set, gpu::kBindingComputeFrame, frameImage.view);
    }
    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    Status prepareFrame(const FrameContext& frame) override;
    void recordCompute(const ComputeContext& c) override;
    std::vector<std::string> passes() const override;
};

Result<Image> createFrameImage(Context& ctx, VkExtent2D extent) {
    ImageDesc desc;
    desc.name = "compute frame";
    desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.width = std::max(1u, extent.width);
    desc.height = std::max(1u, extent.height);
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    return createImage(ctx, desc);
}

Status RayCastFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    if (!layout.pipelineLayout()) {
        SetDesc shared = frameSet;
        shared.capacity = 0;  // set 0 is allocated by the renderer
        TEXMAP_TRY_ASSIGN(
            layout,
            PassLayout::create(
                fc.ctx, {"ray cast pass", {shared}, sizeof(gpu::ObjectConstants), kAllPassStages}));
    }
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> spirv,
        fc.compile({"ray_cast.comp.glsl", ShaderStage::Compute, {}, {}}, "ray_cast.comp.glsl"));
    TEXMAP_TRY_ASSIGN(
        pipeline, createComputePipeline(fc.ctx, spirv, layout.pipelineLayout(), {}, "ray cast"));
    fc.ctx.objects().describe(pipeline.serial(), "camera rays, closest hit, hit records");
    return Ok{};
}

// The instances in view space, the camera, and the frame image at the target's size (its set-0
// descriptor rewritten: set 0 is not bound yet and the last frame has completed).
Status RayCastFeature::prepareFrame(const FrameContext& f) {
    geometry->place(f.view);
    const Camera& cam = *f.camera;
    const double tanHalf = std::tan(glm::radians(cam.fovYDegrees) * 0.5);
    gpu::RayFrame r{};
    r.camera = glm::vec4(float(tanHalf * double(f.extent.width) / double(f.extent.height)),
                         float(tanHalf), float(cam.nearPlane), float(cam.farPlane));
    r.sizes =
        glm::uvec4(f.extent.width, f.extent.height, geometry->instanceCount(), kComputeBandPixels);
    r.queues = glm::uvec4(published.queues, 0, 0, 0);
    std::memcpy(rayFrame.mapped, &r, sizeof r);
    if (frameImage.desc.width == f.extent.width && frameImage.desc.height == f.extent.height)
        return Ok{};
    TEXMAP_TRY_ASSIGN(frameImage, createFrameImage(*ctx, f.extent));
    DescriptorWriter writer;
    writer.storageImage(f.frameSet, gpu::kBindingComputeFrame, frameImage.view);
    writer.update(ctx->device());
    return Ok{};
}

// Per band: the queues emptied (after the previous band's shade passes read them), the rays
// cast, and their results made visible to the shade passes and their indirect dispatches.
void RayCastFeature::recordCompute(const ComputeContext& c) {
    const VkCommandBuffer cmd = c.commands;
    if (c.band.firstRow == 0) {
        frameImage.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // every pixel is written again
        transitionImage(cmd, frameImage, VK_IMAGE_LAYOUT_GENERAL);
    }
    memoryBarrier(cmd,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
                  VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                      VK_ACCESS_2_SHADER_READ_BIT);
    vkCmdUpdateBuffer(cmd, counts.buffer, 0, emptyCounts.size() * sizeof(gpu::ShadeQueueCount),
                      emptyCounts.data());
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    gpu::ObjectConstants constants{};
    constants.indices = glm::uvec4(c.band.firstRow, c.band.rows, 0, 0);
    vkCmdPushConstants(cmd, layout.pipelineLayout(), kAllPassStages, 0, sizeof constants,
                       &constants);
    const uint32_t g = gpu::kRayCastGroupSize;
    vkCmdDispatch(cmd, (c.extent.width + g - 1) / g, (c.band.rows + g - 1) / g, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                  VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

std::vector<std::string> RayCastFeature::passes() const {
    const RayGeometryStats& s = geometry->stats();
    return {"ray cast (ray_cast.comp.glsl): per band of <= " + std::to_string(kComputeBandPixels) +
            " pixels, one camera ray each through " + std::to_string(s.instances) + " objects (" +
            std::to_string(s.meshes) + " BVH meshes, " + std::to_string(s.triangles) +
            " triangles; spheres and planes exact); hit records "
            "with ray-differential derivatives, slots into " +
            std::to_string(published.queues) + " queues"};
}

Result<Buffer> storage(Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags extra,
                       const std::string& label, const std::string& detail) {
    TEXMAP_TRY_ASSIGN(Buffer b,
                      createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra, label));
    ctx.objects().describe(b.buffer.serial(), detail);
    return b;
}

Result<std::unique_ptr<RenderFeature>> createRayCast(FeatureContext& fc) {
    if (std::string why = computePathRefusal(fc.scene, fc.options); !why.empty())
        return makeError("the compute path cannot render this: " + why);
    auto f = std::make_unique<RayCastFeature>();
    f->ctx = &fc.ctx;
    const std::vector<uint32_t> queueOf = shadeQueueOfMaterial(fc.scene, fc.needs);
    uint32_t queues = 1;
    for (uint32_t q : queueOf) queues = std::max(queues, q + 1);
    TEXMAP_TRY_ASSIGN(f->geometry, RayGeometry::create(fc.ctx, fc.scene, queueOf));
    TEXMAP_TRY_ASSIGN(f->rayFrame, createBuffer(fc.ctx, sizeof(gpu::RayFrame),
                                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "ray frame"));
    const VkDeviceSize band = kComputeBandPixels;
    TEXMAP_TRY_ASSIGN(f->hits, storage(fc.ctx, band * sizeof(gpu::HitRecord), 0, "hit records",
                                       std::to_string(band) + " x HitRecord (one band)"));
    TEXMAP_TRY_ASSIGN(f->queues,
                      storage(fc.ctx, band * queues * 4, 0, "shade queues",
                              std::to_string(queues) + " queues x " + std::to_string(band) +
                                  " slots (misses, then one per shade pass)"));
    TEXMAP_TRY_ASSIGN(
        f->counts, storage(fc.ctx, queues * sizeof(gpu::ShadeQueueCount),
                           VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           "shade queue counts", "entries and indirect dispatch per queue"));
    gpu::ShadeQueueCount empty{};
    empty.dispatch = glm::uvec4(0, 1, 1, 0);
    f->emptyCounts.assign(queues, empty);
    TEXMAP_TRY_ASSIGN(f->frameImage, createFrameImage(fc.ctx, {1, 1}));
    f->published = {f->counts.buffer, queues};
    fc.wavefront = &f->published;
    return std::unique_ptr<RenderFeature>(std::move(f));
}

std::string rayCastNotNeeded(const Scene&, const SceneFeatures&) {
    return "";  // the compute path always casts its rays (a scene without objects: all misses)
}

}  // namespace

const FeatureInfo kRayCastFeature = {
    "ray cast",
    "ray geometry (BVHs, exact shapes), hit records, shade queues, the compute frame and the "
    "ray-cast pass",
    rayCastNotNeeded, createRayCast};

}  // namespace texmap
