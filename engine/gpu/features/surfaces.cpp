#include "surfaces.h"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <map>
#include <tuple>

#include "../../../shaders/shared/gpu_types.h"
#include "../pipelines.h"
#include "../resources.h"
#include "core/closed_mesh.h"
#include "core/defects.h"
#include "core/displacement.h"
#include "displacement.h"
#include "meshes.h"

namespace texmap {

namespace {

// Measured on lavapipe (Mesa 22.3.6): one draw whose tessellator makes more than about 2^17
// triangles comes out wrong (a 4 x 8 sphere, 48 patches: right at level 40, 115,200 triangles;
// wrong at 44, 139,392), so tessellated meshes are drawn in chunks of patches that stay under
// half of that.
constexpr uint64_t kMaxTessellatedTrianglesPerDraw = 65536;

// The materials that share one surface pipeline: same kind and variant (hence the same shader and
// the same set-1 bindings).
struct SurfaceGroup {
    std::string kind;
    uint32_t variant = 0;
    uint32_t shading = 0;  // specialization constant 1 (core/surface_options.h, shadingVariant)
    // Specialization constants 0-3 of every stage (common/lighting.glsl for 2 and 3).
    SpecializationValues constants(const Scene& scene, bool firstLightOnly) const;
    // Set 1: the material's uniform buffer (kBindingMaterialUniform), then its textures.
    std::vector<BindingDesc> materialBindings;
    PassLayout layout;
    UniquePipeline pipeline;
};

// The variant, the shading, the scene's light count and its point lights (bit i for light i):
// the lighting loop's bound and each light's kind, known when the pipeline is built. With the
// light-constants-first-only defect, the count is at most 1.
SpecializationValues SurfaceGroup::constants(const Scene& scene, bool firstLightOnly) const {
    uint32_t count = uint32_t(scene.lights.size()), pointLights = 0;
    if (firstLightOnly) count = std::min(count, 1u);
    for (uint32_t i = 0; i < count; ++i)
        if (scene.lights[i].kind == LightKind::Point) pointLights |= 1u << i;
    return {variant, shading, count, pointLights};
}

class SurfacesFeature final : public RenderFeature {
  public:
    const Scene* scene = nullptr;
    const GpuMeshes* meshes = nullptr;
    const DisplacedMeshes* displaced =
        nullptr;  // compute-refined meshes, drawn in the base's place
    VkShaderStageFlags stages = kAllPassStages;  // FeatureContext::passStages
    Buffer materials;                            // set 0: MaterialParams[] for the compute passes
    Buffer materialUniforms;  // set 1: one slot per material (common/drawn_material.glsl)
    VkDeviceSize materialUniformStride = 0;
    std::vector<SurfaceGroup> groups;
    std::vector<int> groupOf;  // per material; -1 unused
    // Per object: its mesh is closed and faces out (core/closed_mesh.h) and nothing moves its
    // surface (displacement), so its back faces may be culled where cullMode allows; and
    // its mesh's box (object space). With the cull-every-mesh defect, every object.
    std::vector<bool> cullable;
    std::vector<MeshBox> boxes;
    bool cullAll = false;
    bool firstLightOnly = false;                // the light-constants-first-only defect
    std::vector<VkDescriptorSet> materialSets;  // per material; null where it is not drawn
    std::vector<MaterialBinding> bindings;

    std::vector<BindingDesc> frameBindings() const override {
        return {{gpu::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, stages}};
    }
    void writeFrameBindings(DescriptorWriter& w, VkDescriptorSet set) const override {
        w.buffer(set, gpu::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials.buffer);
    }
    Status buildPipelines(FeatureContext& fc, const SetDesc& frameSet) override;
    void recordDraws(const DrawContext& dc) override;

    std::vector<std::string> passes() const override;
    VkCullModeFlags cullMode(size_t object, const DrawContext& dc) const;

    Status buildLayouts(FeatureContext& fc, const SetDesc& frameSet);
    Status buildGroupPipeline(FeatureContext& fc, SurfaceGroup& group,
                              const std::vector<uint32_t>& vertex);
    Status addTessellationStages(FeatureContext& fc, const SpecializationValues& constants,
                                 const std::map<std::string, std::string>& defines,
                                 GraphicsPipelineDesc& desc);
    // The tessellated variant's vertex, control and evaluation stages (compiled per group: the
    // evaluation stage reads the group's bump source).
    std::vector<std::vector<uint32_t>> tessellationSpirv;
};

std::vector<gpu::MaterialParams> packMaterials(FeatureContext& fc) {
    std::vector<gpu::MaterialParams> params;
    for (size_t i = 0; i < fc.scene.materials.size(); ++i) {
        const MaterialDesc& m = fc.scene.materials[i];
        PackInputs in;
        in.scene = &fc.scene;
        in.material = i;
        in.needs = &fc.needs.materials[i];
        if (i < fc.textureLevels.size()) in.textureLevels = fc.textureLevels[i];
        in.defects = &fc.options.defects;
        params.push_back(findMaterialKind(m.kind)->pack(m, in));
        packSurfaceOptions(m.surface, params.back());  // the options every kind has
    }
    if (params.empty()) params.emplace_back();
    return params;
}

// The materials storage buffer (set 0, read by index in the compute passes).
Result<Buffer> createMaterialsBuffer(FeatureContext& fc,
                                     const std::vector<gpu::MaterialParams>& params) {
    TEXMAP_TRY_ASSIGN(
        Buffer buffer,
        createBufferWithData(fc.ctx, params.data(), params.size() * sizeof(gpu::MaterialParams),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "materials"));
    fc.ctx.objects().describe(buffer.buffer.serial(),
                              std::to_string(params.size()) + " x MaterialParams");
    return buffer;
}

// The same parameters for the surface pass's uniform buffer (common/drawn_material.glsl): one
// slot per material, `stride` bytes apart (a multiple of minUniformBufferOffsetAlignment, so that
// each material's descriptor can start at its slot).
Result<Buffer> createMaterialUniforms(FeatureContext& fc,
                                      const std::vector<gpu::MaterialParams>& params,
                                      VkDeviceSize& stride) {
    const VkDeviceSize align =
        std::max<VkDeviceSize>(1, fc.ctx.limits().minUniformBufferOffsetAlignment);
    stride = (sizeof(gpu::MaterialParams) + align - 1) / align * align;
    std::vector<uint8_t> bytes(params.size() * stride, 0);
    for (size_t i = 0; i < params.size(); ++i)
        std::memcpy(bytes.data() + i * stride, &params[i], sizeof(gpu::MaterialParams));
    TEXMAP_TRY_ASSIGN(Buffer buffer, createBufferWithData(fc.ctx, bytes.data(), bytes.size(),
                                                          VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                                          "material uniforms"));
    fc.ctx.objects().describe(buffer.buffer.serial(), std::to_string(params.size()) +
                                                          " x MaterialParams, " +
                                                          std::to_string(stride) + " bytes apart");
    return buffer;
}

Status SurfacesFeature::buildLayouts(FeatureContext& fc, const SetDesc& frameSet) {
    SetDesc shared = frameSet;
    shared.capacity = 0;  // set 0 is allocated by the renderer
    for (SurfaceGroup& g : groups) {
        uint32_t count = 0;
        for (size_t i = 0; i < groupOf.size(); ++i)
            count += groupOf[i] == int(&g - groups.data()) ? 1 : 0;
        std::vector<SetDesc> sets = {shared, {g.materialBindings, count}};
        TEXMAP_TRY_ASSIGN(
            g.layout, PassLayout::create(fc.ctx, {"surface/" + g.kind, sets,
                                                  sizeof(gpu::ObjectConstants), fc.passStages}));
    }
    DescriptorWriter writer;
    materialSets.assign(scene->materials.size(), VK_NULL_HANDLE);
    for (size_t i = 0; i < groupOf.size(); ++i) {
        if (groupOf[i] < 0) continue;
        TEXMAP_TRY_ASSIGN(materialSets[i], groups[size_t(groupOf[i])].layout.allocate(1));
        writer.buffer(materialSets[i], gpu::kBindingMaterialUniform,
                      VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, materialUniforms.buffer,
                      i * materialUniformStride, sizeof(gpu::MaterialParams));
        for (const MaterialBinding& b : bindings)
            if (b.material == i)
                writer.sampledImage(materialSets[i], b.desc.binding, b.view, b.sampler);
    }
    writer.update(fc.ctx.device());
    return Ok{};
}

// Displacement in the tessellation stages (core/surface_options.h, "displacement"): the base
// mesh's triangles are patches of three control points, refined and displaced by
// surface.tesc.glsl and surface.tese.glsl, in place of the vertex stage's outputs.
Status SurfacesFeature::addTessellationStages(FeatureContext& fc,
                                              const SpecializationValues& constants,
                                              const std::map<std::string, std::string>& defines,
                                              GraphicsPipelineDesc& desc) {
    if (!fc.ctx.enabled().tessellationShader)
        return makeError("a material displaces in the tessellation stages, which the device " +
                         fc.ctx.info().name +
                         " lacks (tessellationShader): use \"method\": \"compute\"");
    std::string suffix;
    for (const auto& [name, value] : defines) suffix += " + " + name;
    TEXMAP_TRY_ASSIGN(std::vector<uint32_t> vertex,
                      fc.compile({"surface_patch.vert.glsl", ShaderStage::Vertex, {}, {}},
                                 "surface_patch.vert.glsl"));
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> control,
        fc.compile({"surface.tesc.glsl", ShaderStage::TessControl, {}, {}}, "surface.tesc.glsl"));
    TEXMAP_TRY_ASSIGN(std::vector<uint32_t> evaluation,
                      fc.compile({"surface.tese.glsl", ShaderStage::TessEvaluation, defines, {}},
                                 "surface.tese.glsl" + suffix));
    tessellationSpirv.push_back(std::move(vertex));
    tessellationSpirv.push_back(std::move(control));
    tessellationSpirv.push_back(std::move(evaluation));
    const size_t n = tessellationSpirv.size();
    desc.stages[0] = {VK_SHADER_STAGE_VERTEX_BIT, &tessellationSpirv[n - 3], {}};
    desc.stages.push_back(
        {VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, &tessellationSpirv[n - 2], {}});
    desc.stages.push_back(
        {VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, &tessellationSpirv[n - 1], constants});
    desc.topology = VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
    desc.patchControlPoints = 3;
    return Ok{};
}

Status SurfacesFeature::buildGroupPipeline(FeatureContext& fc, SurfaceGroup& g,
                                           const std::vector<uint32_t>& vertex) {
    const MaterialKind* kind = findMaterialKind(g.kind);
    const std::string materialFile = "materials/" + g.kind + ".glsl";
    auto defines = kind->shaderDefines(g.variant);
    defines.merge(shadingDefines(g.shading));
    std::string label = "surface.frag.glsl + " + materialFile;
    for (const auto& [name, value] : defines) label += " + " + name;
    TEXMAP_TRY_ASSIGN(std::vector<uint32_t> fragment,
                      fc.compile({"surface.frag.glsl",
                                  ShaderStage::Fragment,
                                  defines,
                                  {{"texmap/material.glsl", materialFile}}},
                                 label));
    const SpecializationValues constants = g.constants(fc.scene, firstLightOnly);
    GraphicsPipelineDesc desc;
    desc.label = "surface/" + g.kind +
                 (g.shading & gpu::kShadingTessellated ? std::string(" (tessellated)") : "");
    desc.stages = {{VK_SHADER_STAGE_VERTEX_BIT, &vertex, constants},
                   {VK_SHADER_STAGE_FRAGMENT_BIT, &fragment, constants}};
    desc.layout = g.layout.pipelineLayout();
    desc.colorFormat = fc.options.colorFormat;
    desc.depthFormat = fc.options.depthFormat;
    desc.polygonMode = fc.options.wireframe ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL;
    desc.dynamicCullMode = true;  // per object: SurfacesFeature::cullMode
    desc.vertices = {sizeof(gpu::Vertex),
                     {{VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, position)},
                      {VK_FORMAT_R32G32B32_SFLOAT, offsetof(gpu::Vertex, normal)},
                      {VK_FORMAT_R32G32_SFLOAT, offsetof(gpu::Vertex, uv)},
                      {VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(gpu::Vertex, tangent)}}};
    if (g.shading & gpu::kShadingTessellated) {
        // (the bump's defines only: the evaluation stage reads the height, not the kind)
        TEXMAP_TRY(addTessellationStages(fc, constants, shadingDefines(g.shading), desc));
    }
    TEXMAP_TRY_ASSIGN(g.pipeline, createGraphicsPipeline(fc.ctx, desc));
    fc.ctx.objects().describe(
        g.pipeline.serial(),
        "variant " + kind->variantName(g.variant) + ", " + shadingVariantName(g.shading) +
            " (specialization constants 0 = " + std::to_string(g.variant) +
            ", 1 = " + std::to_string(g.shading) + ", 2 = " + std::to_string(constants[2]) +
            " lights)" + (fc.options.wireframe ? ", wireframe" : ""));
    return Ok{};
}

Status SurfacesFeature::buildPipelines(FeatureContext& fc, const SetDesc& frameSet) {
    if (groups.empty()) return Ok{};
    if (!groups.front().layout.pipelineLayout()) TEXMAP_TRY(buildLayouts(fc, frameSet));
    TEXMAP_TRY_ASSIGN(
        std::vector<uint32_t> vertex,
        fc.compile({"surface.vert.glsl", ShaderStage::Vertex, {}, {}}, "surface.vert.glsl"));
    tessellationSpirv.clear();
    tessellationSpirv.reserve(3 * groups.size());  // the stages point into it
    for (SurfaceGroup& g : groups) TEXMAP_TRY(buildGroupPipeline(fc, g, vertex));
    return Ok{};
}

// Back faces are culled for a cullable object whose box lies wholly beyond the near plane (every
// corner's view-space depth above it): then the camera is outside the solid and no clipping cuts
// it open, so every pixel's first surface is a front face (core/closed_mesh.h) and skipping the
// back faces (about half the triangles, and the fragments of those drawn before the front ones)
// leaves the picture as it is. A mirroring model matrix (negative determinant) turns the winding
// over: its front faces are then the clockwise ones. Measured with texmap bench frames (README,
// "Frames against glmark2"): the cube and sphere rows take 0.55-0.7 of their time.
VkCullModeFlags SurfacesFeature::cullMode(size_t object, const DrawContext& dc) const {
    const SceneObject& o = scene->objects[object];
    const glm::dmat4 modelView = dc.view * o.model;
    const bool mirrored = glm::determinant(glm::dmat3(modelView)) < 0.0;
    if (cullAll) return VK_CULL_MODE_BACK_BIT;  // the defect: whatever the mesh and camera
    if (!cullable[object] || !(dc.nearPlane > 0.0)) return VK_CULL_MODE_NONE;
    const MeshBox& b = boxes[object];
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y,
                           corner & 4 ? b.hi.z : b.lo.z);
        const double depth = -(modelView * glm::dvec4(p, 1.0)).z;  // view space looks down -z
        if (!(depth > dc.nearPlane)) return VK_CULL_MODE_NONE;
    }
    return mirrored ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;
}

std::vector<std::string> SurfacesFeature::passes() const {
    if (groups.empty()) return {};
    size_t closed = 0;
    for (bool c : cullable) closed += c ? 1 : 0;
    return {"surfaces: " + std::to_string(scene->objects.size()) + " draws, " +
            std::to_string(closed) +
            " of closed meshes (back faces culled while wholly beyond the near plane)"};
}

void SurfacesFeature::recordDraws(const DrawContext& dc) {
    if (groups.empty()) return;  // the compute path
    VkPipeline bound = VK_NULL_HANDLE;
    for (const SceneObject& o : scene->objects) {
        const SurfaceGroup& g = groups[size_t(groupOf[o.material])];
        if (g.pipeline != bound) {
            vkCmdBindPipeline(dc.commands, VK_PIPELINE_BIND_POINT_GRAPHICS, g.pipeline);
            bound = g.pipeline;
        }
        const VkPipelineLayout layout = g.layout.pipelineLayout();
        if (VkDescriptorSet set = materialSets[o.material])
            vkCmdBindDescriptorSets(dc.commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1,
                                    &set, 0, nullptr);
        gpu::ObjectConstants constants{};
        const glm::dmat4 modelView = dc.view * o.model;
        constants.modelView = glm::mat4(modelView);
        const glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(modelView));
        for (int c = 0; c < 3; ++c)
            constants.normalColumns[c] = glm::vec4(glm::vec3(normalMatrix[c]), 0.0f);
        constants.indices = glm::uvec4(uint32_t(o.material), 0, 0, 0);
        vkCmdPushConstants(dc.commands, layout, dc.passStages, 0, sizeof constants, &constants);
        vkCmdSetCullMode(dc.commands, cullMode(size_t(&o - scene->objects.data()), dc));
        const GpuMesh* refined = displaced ? displaced->find(o.material, o.mesh.get()) : nullptr;
        const GpuMesh& mesh = refined ? *refined : meshes->at(o.mesh.get());
        const VkDeviceSize offset = 0;
        const VkBuffer vertexBuffer = mesh.vertices.buffer;
        vkCmdBindVertexBuffers(dc.commands, 0, 1, &vertexBuffer, &offset);
        // A tessellated mesh goes in draws of at most kMaxTessellatedTrianglesPerDraw generated
        // triangles (lavapipe 22.3 draws garbage beyond about 2^17 in one draw).
        const uint32_t count = mesh.indexed() ? mesh.indexCount : mesh.vertexCount;
        uint32_t step = count;
        if (g.shading & gpu::kShadingTessellated) {
            const uint64_t perPatch = patternTriangleCount(
                displacementLevel(scene->materials[o.material].surface.displacement.level));
            step = 3 * uint32_t(std::max<uint64_t>(1, kMaxTessellatedTrianglesPerDraw / perPatch));
        }
        if (mesh.indexed())
            vkCmdBindIndexBuffer(dc.commands, mesh.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        for (uint32_t first = 0; first < count; first += step) {
            const uint32_t n = std::min(step, count - first);
            if (mesh.indexed())
                vkCmdDrawIndexed(dc.commands, n, 1, first, 0, 0);
            else
                vkCmdDraw(dc.commands, n, 1, first, 0);  // a soup (RendererOptions::soup)
        }
    }
}

// Groups the used materials by (kind, variant, shading variant), in that order; each group's
// set-1 bindings are those the other features published for its materials (the same for the
// whole group: the kind's variant and the shading variant decide them).
void groupMaterials(const FeatureContext& fc, SurfacesFeature& f) {
    std::map<std::tuple<std::string, uint32_t, uint32_t>, std::vector<size_t>> byKey;
    for (size_t i = 0; i < fc.scene.materials.size(); ++i) {
        if (!fc.needs.used[i]) continue;
        const MaterialDesc& m = fc.scene.materials[i];
        byKey[{m.kind, findMaterialKind(m.kind)->variant(m), shadingVariant(m.surface)}].push_back(
            i);
    }
    f.groupOf.assign(fc.scene.materials.size(), -1);
    for (const auto& [key, materials] : byKey) {
        SurfaceGroup g;
        g.kind = std::get<0>(key);
        g.variant = std::get<1>(key);
        g.shading = std::get<2>(key);
        g.materialBindings.push_back(
            {gpu::kBindingMaterialUniform, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fc.passStages});
        for (const MaterialBinding& b : fc.materialBindings)
            if (b.material == materials.front()) g.materialBindings.push_back(b.desc);
        for (size_t i : materials) f.groupOf[i] = int(f.groups.size());
        f.groups.push_back(std::move(g));
    }
}

Result<std::unique_ptr<RenderFeature>> createSurfaces(FeatureContext& fc) {
    // The compute path casts rays and has no triangles to outline.
    if (fc.options.wireframe && fc.options.path != RenderPath::Raster)
        return makeError("wireframe draws the rasterized surfaces' edges: not with --path " +
                         std::string(renderPathName(fc.options.path)));
    auto feature = std::make_unique<SurfacesFeature>();
    feature->scene = &fc.scene;
    feature->meshes = fc.meshes;
    feature->displaced = fc.displaced;
    feature->stages = fc.passStages;
    feature->bindings = fc.materialBindings;
    const std::vector<gpu::MaterialParams> params = packMaterials(fc);
    TEXMAP_TRY_ASSIGN(feature->materials, createMaterialsBuffer(fc, params));
    // The compute path shares only the materials buffer; it shades in wavefront_shade.h.
    if (fc.options.path == RenderPath::Raster) {
        groupMaterials(fc, *feature);
        TEXMAP_TRY_ASSIGN(feature->materialUniforms,
                          createMaterialUniforms(fc, params, feature->materialUniformStride));
    }
    // Which objects may lose their back faces: closed, outward meshes (one check per mesh),
    // filled (a wireframe shows every edge), not displaced.
    std::map<const Mesh*, bool> closed;
    for (const SceneObject& o : fc.scene.objects) {
        auto [it, inserted] = closed.try_emplace(o.mesh.get(), false);
        if (inserted) it->second = isClosedOutward(*o.mesh);
        feature->cullable.push_back(it->second && !fc.options.wireframe &&
                                    !fc.scene.materials[o.material].surface.displacement.enabled);
        feature->boxes.push_back(meshBox(*o.mesh));
    }
    feature->cullAll = hasDefect(fc.options.defects, "cull-every-mesh");
    feature->firstLightOnly = hasDefect(fc.options.defects, "light-constants-first-only");
    return std::unique_ptr<RenderFeature>(std::move(feature));
}

std::string surfacesNotNeeded(const Scene& scene, const SceneFeatures&) {
    return scene.objects.empty() ? "the scene has no objects" : "";
}

}  // namespace

const FeatureInfo kSurfacesFeature = {"surfaces", "materials, surface pipelines and draws",
                                      surfacesNotNeeded, createSurfaces};

}  // namespace texmap
