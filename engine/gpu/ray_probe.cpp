#include "ray_probe.h"

#include <cstring>

#include "../../shaders/shared/gpu_types.h"
#include "compute_dispatch.h"
#include "descriptor_writer.h"
#include "pipelines.h"
#include "ray_geometry.h"

namespace texmap {

struct RayProbe::Impl {
    Context& ctx;
    std::unique_ptr<RayGeometry> geometry;
    PassLayout layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    UniquePipeline pipeline;
    GpuTimer timer;
    Buffer rays, hits;
    size_t capacity = 0;
    explicit Impl(Context& c) : ctx(c) {}

    Status ensureCapacity(size_t count) {
        if (count <= capacity && rays.buffer) return Ok{};
        capacity = std::max<size_t>(count, 1);
        TEXMAP_TRY_ASSIGN(rays, createBuffer(ctx, capacity * sizeof(gpu::RayProbeRay),
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "probe rays"));
        TEXMAP_TRY_ASSIGN(hits, createBuffer(ctx, capacity * sizeof(gpu::RayProbeHit),
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "probe hits"));
        DescriptorWriter writer;
        geometry->write(writer, set);
        writer.buffer(set, gpu::kBindingProbeRays, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, rays.buffer);
        writer.buffer(set, gpu::kBindingProbeHits, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, hits.buffer);
        writer.update(ctx.device());
        return Ok{};
    }
};

RayProbe::RayProbe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayProbe::~RayProbe() = default;

Result<std::unique_ptr<RayProbe>> RayProbe::create(Context& ctx, ShaderCompiler& compiler,
                                                   const Scene& scene, const glm::dmat4& view,
                                                   const DefectSet& defects) {
    auto impl = std::make_unique<Impl>(ctx);
    TEXMAP_TRY_ASSIGN(
        impl->geometry,
        RayGeometry::create(ctx, scene, std::vector<uint32_t>(scene.materials.size())));
    impl->geometry->place(view);
    const VkShaderStageFlags c = VK_SHADER_STAGE_COMPUTE_BIT;
    std::vector<BindingDesc> bindings = RayGeometry::bindings(c);
    bindings.push_back({gpu::kBindingProbeRays, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c});
    bindings.push_back({gpu::kBindingProbeHits, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c});
    TEXMAP_TRY_ASSIGN(
        impl->layout,
        PassLayout::create(ctx, {"ray probe", {{bindings, 1}}, sizeof(gpu::RayProbeConstants), c}));
    TEXMAP_TRY_ASSIGN(impl->set, impl->layout.allocate(0));
    ShaderSource source{"ray_probe.comp.glsl", ShaderStage::Compute, {}, {}};
    for (const std::string& name : defects)
        if (const DefectInfo* d = findDefect(name); d && *d->define)
            source.defines[d->define] = d->value;
    TEXMAP_TRY_ASSIGN(CompiledShader shader, compiler.compile(source));
    TEXMAP_TRY_ASSIGN(
        impl->pipeline,
        createComputePipeline(ctx, shader.spirv, impl->layout.pipelineLayout(), {}, "ray probe"));
    TEXMAP_TRY_ASSIGN(impl->timer, GpuTimer::create(ctx, 2, "ray probe timestamps"));
    TEXMAP_TRY(impl->ensureCapacity(1));
    return std::unique_ptr<RayProbe>(new RayProbe(std::move(impl)));
}

Result<std::vector<ProbeHit>> RayProbe::trace(const std::vector<ProbeRay>& rays) {
    Impl& p = *impl_;
    TEXMAP_TRY(p.ensureCapacity(rays.size()));
    auto* in = static_cast<gpu::RayProbeRay*>(p.rays.mapped);
    for (size_t i = 0; i < rays.size(); ++i)
        in[i] = {glm::vec4(rays[i].origin, rays[i].tMin),
                 glm::vec4(rays[i].direction, rays[i].tMax)};
    gpu::RayProbeConstants constants{};
    constants.counts = glm::uvec4(uint32_t(rays.size()), p.geometry->instanceCount(), 0, 0);
    TEXMAP_TRY(timedDispatch(p.ctx, p.timer,
                             {p.pipeline, &p.layout, p.set, &constants, sizeof constants,
                              uint32_t((rays.size() + 63) / 64), 1, 1}));
    std::vector<ProbeHit> out(rays.size());
    const auto* results = static_cast<const gpu::RayProbeHit*>(p.hits.mapped);
    for (size_t i = 0; i < rays.size(); ++i)
        out[i] = {results[i].ids.x != 0, results[i].hit.x, results[i].ids.y,
                  glm::vec2(results[i].hit.y, results[i].hit.z)};
    return out;
}

}  // namespace texmap
