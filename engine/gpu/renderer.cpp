#include "renderer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "core/texture_image.h"
#include "pipelines.h"
#include "vk_check.h"

namespace texmap {

namespace {

// Linear float32: no 8-bit rounding before the comparison, and on lavapipe (Mesa 22.3) cheaper
// than RGBA16F, whose half conversion costs more than the wider writes (default scene, 1280x720,
// warm: RGBA8 18 ms, RGBA32F 24 ms, RGBA16F 32 ms GPU time, measured side by side).
constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};

struct GpuMesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
};

struct SurfacePipeline {
    std::string kind;
    uint32_t variant = 0;
    UniquePipeline pipeline;
};

struct Target {
    int width = 0, height = 0;
    Image color;
    Image depth;
    Buffer readback;
};

VkFormat vulkanFormat(TexelFormat f) {
    switch (f) {
        case TexelFormat::Rgba8Srgb:
            return VK_FORMAT_R8G8B8A8_SRGB;
        case TexelFormat::Rgba8Unorm:
            return VK_FORMAT_R8G8B8A8_UNORM;
        case TexelFormat::Rgba32Float:
            return VK_FORMAT_R32G32B32A32_SFLOAT;
    }
    return VK_FORMAT_UNDEFINED;
}

}  // namespace

const char* builtKindName(BuiltKind kind) {
    switch (kind) {
        case BuiltKind::Buffer:
            return "buffer";
        case BuiltKind::Image2D:
            return "2D image";
        case BuiltKind::Image3D:
            return "3D image";
        case BuiltKind::CubeMap:
            return "cube map";
        case BuiltKind::NoiseTable:
            return "noise table";
        case BuiltKind::Sampler:
            return "sampler";
        case BuiltKind::Shader:
            return "shader";
        case BuiltKind::GraphicsPipeline:
            return "graphics pipeline";
        case BuiltKind::ComputePipeline:
            return "compute pipeline";
        case BuiltKind::TessellationPipeline:
            return "tessellation pipeline";
    }
    return "?";
}

struct Renderer::Impl {
    Context& ctx;
    ShaderCompiler& compiler;
    Scene scene;
    std::vector<BuiltItem>* log = nullptr;

    std::map<const Mesh*, GpuMesh> meshes;
    Buffer materials;
    Buffer frameUniforms;
    std::unique_ptr<Image> environment;
    UniqueSampler environmentSampler;
    UniqueDescriptorSetLayout setLayout;
    UniquePipelineLayout pipelineLayout;
    UniqueDescriptorPool descriptorPool;
    VkDescriptorSet descriptorSet = VK_NULL_HANDLE;
    std::vector<SurfacePipeline> surfaces;
    UniquePipeline background;
    UniqueQueryPool timestamps;
    std::unique_ptr<Target> target;

    Impl(Context& c, ShaderCompiler& s, const Scene& sc) : ctx(c), compiler(s), scene(sc) {}

    void record(BuiltKind kind, std::string name, std::string detail) {
        log->push_back({kind, std::move(name), std::move(detail)});
    }

    Result<std::vector<uint32_t>> shader(const ShaderSource& source, const std::string& label) {
        TEXMAP_TRY_ASSIGN(CompiledShader compiled, compiler.compile(source));
        record(BuiltKind::Shader, label,
               std::string(shaderStageName(source.stage)) + ", " +
                   std::to_string(compiled.spirv.size() * 4) + " bytes of SPIR-V" +
                   (compiled.fromCache ? " (from cache)" : " (compiled)"));
        return std::move(compiled.spirv);
    }

    Status buildMeshes() {
        for (const SceneObject& o : scene.objects) {
            const Mesh* mesh = o.mesh.get();
            if (meshes.count(mesh)) continue;
            std::vector<Vertex> vertices(mesh->positions.size());
            for (size_t i = 0; i < vertices.size(); ++i)
                vertices[i] = {mesh->positions[i], mesh->normals[i], mesh->uvs[i]};
            GpuMesh gpu;
            TEXMAP_TRY_ASSIGN(
                gpu.vertices,
                createBufferWithData(ctx, vertices.data(), vertices.size() * sizeof(Vertex),
                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT));
            TEXMAP_TRY_ASSIGN(gpu.indices, createBufferWithData(ctx, mesh->indices.data(),
                                                                mesh->indices.size() * 4,
                                                                VK_BUFFER_USAGE_INDEX_BUFFER_BIT));
            gpu.indexCount = uint32_t(mesh->indices.size());
            record(BuiltKind::Buffer, "mesh " + mesh->name,
                   std::to_string(vertices.size()) + " vertices, " +
                       std::to_string(mesh->triangleCount()) + " triangles");
            meshes.emplace(mesh, std::move(gpu));
        }
        return Ok{};
    }

    Status buildMaterials() {
        std::vector<gpu::MaterialParams> params;
        for (const MaterialDesc& m : scene.materials)
            params.push_back(findMaterialKind(m.kind)->pack(m));
        if (params.empty()) params.emplace_back();
        TEXMAP_TRY_ASSIGN(
            materials,
            createBufferWithData(ctx, params.data(), params.size() * sizeof(gpu::MaterialParams),
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
        record(BuiltKind::Buffer, "materials", std::to_string(params.size()) + " x MaterialParams");
        TEXMAP_TRY_ASSIGN(frameUniforms, createBuffer(ctx, sizeof(gpu::FrameUniforms),
                                                      VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
        record(BuiltKind::Buffer, "frame uniforms",
               std::to_string(sizeof(gpu::FrameUniforms)) + " bytes");
        return Ok{};
    }

    Status buildEnvironment() {
        TEXMAP_TRY_ASSIGN(TextureImage image,
                          loadTextureImage(scene.environment.image, ColorRole::Color));
        ImageDesc desc;
        desc.name = scene.environment.image;
        desc.kind = ImageKind::Image2D;
        desc.format = vulkanFormat(image.format);
        desc.width = uint32_t(image.width);
        desc.height = uint32_t(image.height);
        desc.mipLevels = 1;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        TEXMAP_TRY_ASSIGN(Image created, createImage(ctx, desc));
        environment = std::make_unique<Image>(std::move(created));
        TEXMAP_TRY(uploadImage(ctx, *environment, image.texels.data(), image.texels.size()));
        record(BuiltKind::Image2D, "environment " + scene.environment.image,
               std::to_string(image.width) + "x" + std::to_string(image.height) + " " +
                   texelFormatName(image.format) +
                   (image.sanitizedTexels
                        ? ", " + std::to_string(image.sanitizedTexels) + " NaN/Inf texels replaced"
                        : ""));
        // Linear, one level; u repeats (longitude wraps), v clamps (the poles do not).
        VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        info.magFilter = VK_FILTER_LINEAR;
        info.minFilter = VK_FILTER_LINEAR;
        info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
        info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        info.maxLod = 0.0f;
        VkSampler sampler = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
        environmentSampler = UniqueSampler(ctx.device(), sampler);
        record(BuiltKind::Sampler, "environment", "linear, repeat u, clamp v, level 0");
        return Ok{};
    }

    Status buildDescriptors() {
        std::vector<VkDescriptorSetLayoutBinding> bindings = {
            {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
             VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
            {gpu::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        };
        if (environment)
            bindings.push_back({gpu::kBindingEnvironment, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
        VkDescriptorSetLayoutCreateInfo layoutInfo{
            VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        layoutInfo.bindingCount = uint32_t(bindings.size());
        layoutInfo.pBindings = bindings.data();
        VkDescriptorSetLayout rawLayout = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateDescriptorSetLayout(ctx.device(), &layoutInfo, nullptr, &rawLayout));
        setLayout = UniqueDescriptorSetLayout(ctx.device(), rawLayout);

        VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                 sizeof(gpu::ObjectConstants)};
        VkPipelineLayoutCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pipelineInfo.setLayoutCount = 1;
        pipelineInfo.pSetLayouts = &rawLayout;
        pipelineInfo.pushConstantRangeCount = 1;
        pipelineInfo.pPushConstantRanges = &push;
        VkPipelineLayout rawPipelineLayout = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreatePipelineLayout(ctx.device(), &pipelineInfo, nullptr, &rawPipelineLayout));
        pipelineLayout = UniquePipelineLayout(ctx.device(), rawPipelineLayout);

        std::vector<VkDescriptorPoolSize> sizes = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
        if (environment) sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1});
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = uint32_t(sizes.size());
        poolInfo.pPoolSizes = sizes.data();
        VkDescriptorPool rawPool = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateDescriptorPool(ctx.device(), &poolInfo, nullptr, &rawPool));
        descriptorPool = UniqueDescriptorPool(ctx.device(), rawPool);
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = rawPool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &rawLayout;
        TEXMAP_VK(vkAllocateDescriptorSets(ctx.device(), &alloc, &descriptorSet));

        VkDescriptorBufferInfo frameInfo{frameUniforms.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorBufferInfo materialInfo{materials.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorImageInfo envInfo{};
        std::vector<VkWriteDescriptorSet> writes(2, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
        writes[0].dstSet = descriptorSet;
        writes[0].dstBinding = gpu::kBindingFrame;
        writes[0].descriptorCount = 1;
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &frameInfo;
        writes[1].dstSet = descriptorSet;
        writes[1].dstBinding = gpu::kBindingMaterials;
        writes[1].descriptorCount = 1;
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[1].pBufferInfo = &materialInfo;
        if (environment) {
            envInfo = {environmentSampler, environment->view,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w.dstSet = descriptorSet;
            w.dstBinding = gpu::kBindingEnvironment;
            w.descriptorCount = 1;
            w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            w.pImageInfo = &envInfo;
            writes.push_back(w);
        }
        vkUpdateDescriptorSets(ctx.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
        return Ok{};
    }

    Status buildPipelines(const SceneFeatures& features) {
        if (!features.surfaceVariants.empty()) {
            TEXMAP_TRY_ASSIGN(
                std::vector<uint32_t> vertex,
                shader({"surface.vert.glsl", ShaderStage::Vertex, {}, {}}, "surface.vert.glsl"));
            for (const auto& [kind, variants] : features.surfaceVariants) {
                const std::string materialFile = "materials/" + kind + ".glsl";
                TEXMAP_TRY_ASSIGN(std::vector<uint32_t> fragment,
                                  shader({"surface.frag.glsl",
                                          ShaderStage::Fragment,
                                          {},
                                          {{"texmap/material.glsl", materialFile}}},
                                         "surface.frag.glsl + " + materialFile));
                for (uint32_t variant : variants) {
                    GraphicsPipelineDesc desc;
                    desc.vertexSpirv = &vertex;
                    desc.fragmentSpirv = &fragment;
                    desc.fragmentConstants = {variant};
                    desc.layout = pipelineLayout;
                    desc.colorFormat = kColorFormat;
                    desc.depthFormat = kDepthFormat;
                    desc.vertexStride = sizeof(Vertex);
                    desc.vertexAttributes = {
                        {VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                        {VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                        {VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}};
                    TEXMAP_TRY_ASSIGN(UniquePipeline pipeline, createGraphicsPipeline(ctx, desc));
                    record(BuiltKind::GraphicsPipeline, "surface/" + kind,
                           "variant " + findMaterialKind(kind)->variantName(variant) +
                               " (specialization constant 0 = " + std::to_string(variant) + ")");
                    surfaces.push_back({kind, variant, std::move(pipeline)});
                }
            }
        }
        if (environment) {
            TEXMAP_TRY_ASSIGN(std::vector<uint32_t> vertex,
                              shader({"background.vert.glsl", ShaderStage::Vertex, {}, {}},
                                     "background.vert.glsl"));
            TEXMAP_TRY_ASSIGN(std::vector<uint32_t> fragment,
                              shader({"background.frag.glsl", ShaderStage::Fragment, {}, {}},
                                     "background.frag.glsl"));
            GraphicsPipelineDesc desc;
            desc.vertexSpirv = &vertex;
            desc.fragmentSpirv = &fragment;
            desc.layout = pipelineLayout;
            desc.colorFormat = kColorFormat;
            desc.depthFormat = kDepthFormat;
            desc.depthTest = false;
            TEXMAP_TRY_ASSIGN(background, createGraphicsPipeline(ctx, desc));
            record(BuiltKind::GraphicsPipeline, "background",
                   "latitude-longitude environment image");
        }
        VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
        queryInfo.queryCount = 3;
        VkQueryPool pool = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateQueryPool(ctx.device(), &queryInfo, nullptr, &pool));
        timestamps = UniqueQueryPool(ctx.device(), pool);
        return Ok{};
    }

    Status ensureTarget(int width, int height) {
        if (target && target->width == width && target->height == height) return Ok{};
        target.reset();
        auto t = std::make_unique<Target>();
        t->width = width;
        t->height = height;
        ImageDesc color;
        color.name = "colour target";
        color.format = kColorFormat;
        color.width = uint32_t(width);
        color.height = uint32_t(height);
        color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        TEXMAP_TRY_ASSIGN(t->color, createImage(ctx, color));
        ImageDesc depth = color;
        depth.name = "depth target";
        depth.format = kDepthFormat;
        depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        TEXMAP_TRY_ASSIGN(t->depth, createImage(ctx, depth));
        TEXMAP_TRY_ASSIGN(
            t->readback,
            createBuffer(ctx, VkDeviceSize(width) * height * formatTexelBytes(kColorFormat),
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT));
        target = std::move(t);
        return Ok{};
    }

    void writeFrameUniforms(int width, int height) {
        const Camera& cam = scene.camera;
        const double aspect = double(width) / double(height);
        const double tanHalf = std::tan(glm::radians(cam.fovYDegrees) * 0.5);
        glm::dmat4 view = glm::lookAt(cam.position, cam.target, cam.up);
        glm::dmat4 projection =
            glm::perspective(glm::radians(cam.fovYDegrees), aspect, cam.nearPlane, cam.farPlane);
        projection[1][1] *= -1.0;  // Vulkan's framebuffer y points down: image row 0 is the top
        const glm::dvec3 forward = glm::normalize(cam.target - cam.position);
        const glm::dvec3 right = glm::normalize(glm::cross(forward, cam.up));
        const glm::dvec3 up = glm::cross(right, forward);

        gpu::FrameUniforms f{};
        f.projection = glm::mat4(projection);
        f.cameraForward = glm::vec4(glm::vec3(forward), 0.0f);
        f.cameraRight = glm::vec4(glm::vec3(right * tanHalf * aspect), 0.0f);
        f.cameraUp = glm::vec4(glm::vec3(up * tanHalf), 0.0f);
        f.viewport = glm::vec4(float(width), float(height), 0.0f, 0.0f);
        f.ambient = glm::vec4(glm::vec3(scene.ambient), 0.0f);
        f.background = glm::vec4(glm::vec3(scene.environment.color), 1.0f);
        f.environment = glm::vec4(float(scene.environment.intensity), 0.0f, 0.0f, 0.0f);
        f.counts = glm::uvec4(uint32_t(scene.lights.size()), 0, 0, 0);
        for (size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& l = scene.lights[i];
            const uint32_t kind =
                l.kind == LightKind::Point ? gpu::kLightPoint : gpu::kLightDirectional;
            // Lighting is done in view space; transform in double.
            const glm::dvec3 v = l.kind == LightKind::Point
                                     ? glm::dvec3(view * glm::dvec4(l.vector, 1.0))
                                     : glm::dmat3(view) * l.vector;
            f.lights[i].vector = glm::vec4(glm::vec3(v), float(kind));
            f.lights[i].radiance = glm::vec4(glm::vec3(l.radiance), 0.0f);
        }
        std::memcpy(frameUniforms.mapped, &f, sizeof f);
    }

    void recordDraws(VkCommandBuffer cmd) {
        const glm::dmat4 view =
            glm::lookAt(scene.camera.position, scene.camera.target, scene.camera.up);
        const float clear[4] = {float(scene.environment.color.r), float(scene.environment.color.g),
                                float(scene.environment.color.b), 1.0f};
        VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        colorAttachment.imageView = target->color.view;
        colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        std::memcpy(colorAttachment.clearValue.color.float32, clear, sizeof clear);
        VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depthAttachment.imageView = target->depth.view;
        depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depthAttachment.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {uint32_t(target->width), uint32_t(target->height)}};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &colorAttachment;
        rendering.pDepthAttachment = &depthAttachment;
        vkCmdBeginRendering(cmd, &rendering);

        VkViewport viewport{0.0f, 0.0f, float(target->width), float(target->height), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, {uint32_t(target->width), uint32_t(target->height)}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 0, 1,
                                &descriptorSet, 0, nullptr);
        if (background) {
            gpu::ObjectConstants none{};
            vkCmdPushConstants(cmd, pipelineLayout,
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof none, &none);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        }
        VkPipeline bound = VK_NULL_HANDLE;
        for (const SceneObject& o : scene.objects) {
            const MaterialDesc& m = scene.materials[o.material];
            const uint32_t variant = findMaterialKind(m.kind)->variant(m);
            VkPipeline pipeline = VK_NULL_HANDLE;
            for (const SurfacePipeline& s : surfaces)
                if (s.kind == m.kind && s.variant == variant) pipeline = s.pipeline;
            if (pipeline != bound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                bound = pipeline;
            }
            gpu::ObjectConstants constants{};
            const glm::dmat4 modelView = view * o.model;
            constants.modelView = glm::mat4(modelView);
            const glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(modelView));
            for (int c = 0; c < 3; ++c)
                constants.normalColumns[c] = glm::vec4(glm::vec3(normalMatrix[c]), 0.0f);
            constants.indices = glm::uvec4(uint32_t(o.material), 0, 0, 0);
            vkCmdPushConstants(cmd, pipelineLayout,
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof constants, &constants);
            const GpuMesh& mesh = meshes.at(o.mesh.get());
            VkDeviceSize offset = 0;
            VkBuffer vb = mesh.vertices.buffer;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
            vkCmdBindIndexBuffer(cmd, mesh.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
        }
        vkCmdEndRendering(cmd);
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(Context& ctx, ShaderCompiler& compiler,
                                                   const Scene& scene) {
    auto impl = std::make_unique<Impl>(ctx, compiler, scene);
    std::unique_ptr<Renderer> renderer(new Renderer(std::move(impl)));
    Impl& r = *renderer->impl_;
    r.log = &renderer->built_;
    renderer->features_ = deriveFeatures(scene);
    TEXMAP_TRY(r.buildMeshes());
    TEXMAP_TRY(r.buildMaterials());
    if (renderer->features_.environmentImage) TEXMAP_TRY(r.buildEnvironment());
    TEXMAP_TRY(r.buildDescriptors());
    TEXMAP_TRY(r.buildPipelines(renderer->features_));
    return renderer;
}

bool Renderer::hasBuilt(BuiltKind kind) const {
    for (const BuiltItem& b : built_)
        if (b.kind == kind) return true;
    return false;
}

std::vector<LeftOutItem> Renderer::leftOut() const {
    std::vector<LeftOutItem> out;
    const SceneFeatures& f = features_;
    if (!f.environmentImage)
        out.push_back({"environment image, its sampler and the background pipeline",
                       "the scene has no environment.image (background is a clear colour)"});
    if (!f.textures2D)
        out.push_back(
            {"2D material textures and their mip chains", "no material samples a 2D image"});
    if (!f.textures3D)
        out.push_back({"3D textures", "no material samples a volume or baked noise"});
    if (!f.cubeMaps)
        out.push_back({"cube map and its preprocessing pass", "nothing uses environment mapping"});
    if (!f.noiseTables)
        out.push_back(
            {"noise tables (gradients, permutation)", "no material evaluates Perlin noise"});
    if (!f.tessellation) out.push_back({"tessellation pipeline", "no object is displaced"});
    for (const MaterialKind* kind : allMaterialKinds()) {
        const std::string name(kind->name());
        if (!f.surfaceVariants.count(name))
            out.push_back({"surface pipeline and shader for material kind \"" + name + "\"",
                           "no object uses it"});
    }
    return out;
}

Result<Frame> Renderer::render(const RenderOptions& options, RenderTimings* timings) {
    Impl& r = *impl_;
    if (options.width <= 0 || options.height <= 0 || options.samplesPerAxis <= 0)
        return makeError("render size and samples must be positive");
    const int k = options.samplesPerAxis;
    const int width = options.width * k, height = options.height * k;
    TEXMAP_TRY(r.ensureTarget(width, height));
    r.writeFrameUniforms(width, height);

    TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, r.ctx.beginCommands());
    vkCmdResetQueryPool(cmd, r.timestamps, 0, 3);
    r.target->color.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // contents are cleared anyway
    r.target->depth.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    transitionImage(cmd, r.target->color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    transitionImage(cmd, r.target->depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, r.timestamps, 0);
    r.recordDraws(cmd);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, r.timestamps, 1);
    transitionImage(cmd, r.target->color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {uint32_t(width), uint32_t(height), 1};
    vkCmdCopyImageToBuffer(cmd, r.target->color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           r.target->readback.buffer, 1, &copy);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, r.timestamps, 2);
    // The host reads the buffer after the fence; make the transfer write visible to it.
    VkMemoryBarrier2 hostBarrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    hostBarrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    hostBarrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    hostBarrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    hostBarrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &hostBarrier;
    vkCmdPipelineBarrier2(cmd, &dep);

    const auto start = std::chrono::steady_clock::now();
    TEXMAP_TRY(r.ctx.submitAndWait(cmd));
    const auto end = std::chrono::steady_clock::now();

    uint64_t stamps[3] = {};
    TEXMAP_VK(vkGetQueryPoolResults(r.ctx.device(), r.timestamps, 0, 3, sizeof stamps, stamps,
                                    sizeof(uint64_t),
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    if (timings) {
        const double period = r.ctx.limits().timestampPeriod;  // ns per tick
        timings->gpuMs = double(stamps[1] - stamps[0]) * period * 1e-6;
        timings->readbackMs = double(stamps[2] - stamps[1]) * period * 1e-6;
        timings->submitWaitMs = std::chrono::duration<double, std::milli>(end - start).count();
    }

    Frame frame(width, height);
    std::memcpy(frame.rgba.data(), r.target->readback.mapped, frame.rgba.size() * sizeof(glm::vec4));
    if (k > 1) return downsample(frame, k);
    return frame;
}

}  // namespace texmap
