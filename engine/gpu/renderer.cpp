#include "renderer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "core/materials/noise_family.h"
#include "core/materials/texture_materials.h"
#include "core/noise_tables.h"
#include "core/texture_image.h"
#include "gpu_types.h"
#include "pipelines.h"
#include "vk_check.h"

namespace texmap {

namespace {

// Linear float32: no 8-bit rounding before the comparison, and on lavapipe (Mesa 22.3) cheaper
// than RGBA16F, whose half conversion costs more than the wider writes (default scene, 1280x720,
// warm: RGBA8 18 ms, RGBA32F 24 ms, RGBA16F 32 ms GPU time, measured side by side).
constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kBakedFieldFormat = VK_FORMAT_R32_SFLOAT;
// Every pass sees the same push constants and set 0.
constexpr VkShaderStageFlags kStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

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

// One descriptor of a set: a buffer or an image (the other pointer null).
VkWriteDescriptorSet descriptorWrite(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                                     const VkDescriptorBufferInfo* buffer,
                                     const VkDescriptorImageInfo* image) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = buffer;
    w.pImageInfo = image;
    return w;
}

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
    Buffer noiseTables;
    // One 3D texture per material with the baked strategy.
    struct BakedField {
        size_t material = 0;
        Image image;
        VkDescriptorSet readSet = VK_NULL_HANDLE;   // sampler3D, surface pass
        VkDescriptorSet writeSet = VK_NULL_HANDLE;  // image3D, bake pass
    };
    std::vector<BakedField> baked;
    // One texture per image or volume material, with its own sampler.
    struct MaterialTexture {
        size_t material = 0;
        Image image;
        UniqueSampler sampler;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    std::vector<MaterialTexture> textures;
    UniqueSampler bakedSampler;
    UniqueDescriptorSetLayout bakedReadLayout, bakedWriteLayout;
    UniquePipelineLayout bakePipelineLayout;
    std::vector<std::pair<std::pair<std::string, uint32_t>, UniquePipeline>> bakePipelines;
    std::vector<gpu::MaterialParams> packed;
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
        std::vector<gpu::MaterialParams>& params = packed;
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            const MaterialDesc& m = scene.materials[i];
            params.push_back(findMaterialKind(m.kind)->pack(m));
            if (isNoiseFamily(m) && isBaked(m)) {
                const BakeDomain d = noiseBakeDomain(scene, i);
                params.back().bakeOrigin = glm::vec4(glm::vec3(d.origin), 0.0f);
                params.back().bakeInvExtent = glm::vec4(glm::vec3(1.0 / d.extent), 0.0f);
            }
        }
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
        TEXMAP_TRY(requireFormatFeatures(
            ctx, desc.format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
            "environment image \"" + desc.name + "\" (sampled with linear filtering)"));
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

    Status buildNoiseTables() {
        const NoiseTables tables = makeNoiseTables(scene.noiseSeed);
        const gpu::NoiseTablesGpu g = packNoiseTables(tables);
        TEXMAP_TRY_ASSIGN(noiseTables, createBufferWithData(ctx, &g, sizeof g,
                                                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
        record(BuiltKind::NoiseTable, "noise tables (seed " + std::to_string(scene.noiseSeed) + ")",
               "256 gradients by rejection sampling + permutation, " + std::to_string(sizeof g) +
                   " bytes");
        return Ok{};
    }

    Status buildBakedImages() {
        bool any = false;
        for (const SceneObject& o : scene.objects) {
            const MaterialDesc& m = scene.materials[o.material];
            any = any || (isNoiseFamily(m) && isBaked(m));
        }
        if (!any) return Ok{};  // the 3D textures are volumes, not baked noise
        TEXMAP_TRY(requireFormatFeatures(
            ctx, kBakedFieldFormat,
            VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
            "baked noise (R32_SFLOAT storage image, sampled with linear filtering)"));
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            const MaterialDesc& m = scene.materials[i];
            bool used = false;
            for (const SceneObject& o : scene.objects) used = used || o.material == i;
            if (!used || !isNoiseFamily(m) || !isBaked(m)) continue;
            const BakeDomain d = noiseBakeDomain(scene, i);
            ImageDesc desc;
            desc.name = "baked field of " + m.name;
            desc.kind = ImageKind::Image3D;
            desc.format = kBakedFieldFormat;
            desc.width = desc.height = desc.depth = uint32_t(d.resolution);
            desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
            BakedField field;
            field.material = i;
            TEXMAP_TRY_ASSIGN(field.image, createImage(ctx, desc));
            record(BuiltKind::Image3D, desc.name,
                   std::to_string(d.resolution) + "^3 R32F over q-box " +
                       std::to_string(d.extent.x) + " x " + std::to_string(d.extent.y) + " x " +
                       std::to_string(d.extent.z));
            baked.push_back(std::move(field));
        }
        VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        info.magFilter = info.minFilter = VK_FILTER_LINEAR;  // trilinear in u, v, w
        info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        info.addressModeU = info.addressModeV = info.addressModeW =
            VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        VkSampler sampler = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
        bakedSampler = UniqueSampler(ctx.device(), sampler);
        record(BuiltKind::Sampler, "baked fields", "linear in u, v, w, clamp to edge");
        return Ok{};
    }

    static VkSamplerAddressMode addressMode(const std::string& wrap) {
        if (wrap == "mirror") return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        if (wrap == "clamp") return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        if (wrap == "border") return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        if (wrap == "mirror-clamp") return VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE;
        return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }

    // Image and volume materials: their texture (mip chain on the GPU), sampler and level count.
    Status buildTextures() {
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            const MaterialDesc& m = scene.materials[i];
            bool used = false;
            for (const SceneObject& o : scene.objects) used = used || o.material == i;
            if (!used || !usesTexture(m)) continue;
            MaterialTexture t;
            t.material = i;
            ImageDesc desc;
            std::vector<uint8_t> texels;
            std::string detail;
            if (m.kind == "image") {
                TEXMAP_TRY_ASSIGN(
                    TextureImage image,
                    loadTextureImage(m.option("file"), m.option("colorspace") == "srgb"
                                                           ? ColorRole::Color
                                                           : ColorRole::Data));
                desc.name = m.option("file");
                desc.kind = ImageKind::Image2D;
                desc.format = vulkanFormat(image.format);
                desc.width = uint32_t(image.width);
                desc.height = uint32_t(image.height);
                texels = std::move(image.texels);
                detail = std::string(texelFormatName(image.format));
            } else {
                const uint32_t n = uint32_t(m.scalar("resolution"));
                desc.name = "volume of " + m.name;
                desc.kind = ImageKind::Image3D;
                desc.format = VK_FORMAT_R8G8B8A8_SRGB;
                desc.width = desc.height = desc.depth = n;
                texels = generateVolume(m);
                detail = m.option("generate") + ", RGBA8 sRGB";
            }
            desc.mipLevels = m.option("mipmaps") == "true" ? 0u : 1u;
            desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
            const std::string& filter = m.option("filter");
            if (filter != "nearest")
                TEXMAP_TRY(requireFormatFeatures(
                    ctx, desc.format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
                    "texture \"" + desc.name + "\" (filter " + filter + ")"));
            TEXMAP_TRY_ASSIGN(t.image, createImage(ctx, desc));
            TEXMAP_TRY(uploadImage(ctx, t.image, texels.data(), texels.size()));
            packed[i].integers.y = t.image.desc.mipLevels;
            record(desc.kind == ImageKind::Image3D ? BuiltKind::Image3D : BuiltKind::Image2D,
                   desc.name,
                   std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                       (desc.kind == ImageKind::Image3D ? "x" + std::to_string(desc.depth) : "") +
                       " " + detail + ", " + std::to_string(t.image.desc.mipLevels) +
                       " mip levels (GPU blits)");

            VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
            const VkFilter f = filter == "nearest" ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
            info.magFilter = info.minFilter = f;
            info.mipmapMode = filter == "trilinear" ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                    : VK_SAMPLER_MIPMAP_MODE_NEAREST;
            info.addressModeU = addressMode(m.option("wrapU"));
            info.addressModeV = addressMode(m.option("wrapV"));
            info.addressModeW = addressMode(m.option("wrapW"));
            for (VkSamplerAddressMode a : {info.addressModeU, info.addressModeV, info.addressModeW})
                if (a == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE && !ctx.mirrorClampToEdge())
                    return makeError(m.name + ": wrap mirror-clamp is not supported by " +
                                     ctx.info().name);
            const float maxBias = ctx.limits().maxSamplerLodBias;
            info.mipLodBias = std::clamp(float(m.scalar("lodBias")), -maxBias, maxBias);
            info.maxLod = VK_LOD_CLAMP_NONE;
            info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
            const double anisotropy = m.scalar("anisotropy");
            if (anisotropy > 1.0) {
                if (!ctx.features().samplerAnisotropy)
                    return makeError(m.name + ": anisotropic filtering is not supported by " +
                                     ctx.info().name);
                info.anisotropyEnable = VK_TRUE;
                info.maxAnisotropy = std::min(float(anisotropy), ctx.limits().maxSamplerAnisotropy);
            }
            VkSampler sampler = VK_NULL_HANDLE;
            TEXMAP_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
            t.sampler = UniqueSampler(ctx.device(), sampler);
            record(BuiltKind::Sampler, m.name,
                   filter + ", wrap " + m.option("wrapU") + "/" + m.option("wrapV") +
                       (desc.kind == ImageKind::Image3D ? "/" + m.option("wrapW") : "") +
                       (anisotropy > 1.0 ? ", anisotropy " + std::to_string(int(info.maxAnisotropy))
                                         : "") +
                       (info.mipLodBias != 0.0f ? ", LOD bias " + std::to_string(info.mipLodBias)
                                                : ""));
            textures.push_back(std::move(t));
        }
        // The level counts went into the packed parameters (the lecture's lookup reads them).
        std::memcpy(materials.mapped, packed.data(), packed.size() * sizeof(gpu::MaterialParams));
        return Ok{};
    }

    Result<UniqueDescriptorSetLayout> makeSetLayout(
        const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
        VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        info.bindingCount = uint32_t(bindings.size());
        info.pBindings = bindings.data();
        VkDescriptorSetLayout raw = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateDescriptorSetLayout(ctx.device(), &info, nullptr, &raw));
        return UniqueDescriptorSetLayout(ctx.device(), raw);
    }

    Result<UniquePipelineLayout> makePipelineLayout(
        const std::vector<VkDescriptorSetLayout>& sets) {
        VkPushConstantRange push{kStages, 0, sizeof(gpu::ObjectConstants)};
        VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        info.setLayoutCount = uint32_t(sets.size());
        info.pSetLayouts = sets.data();
        info.pushConstantRangeCount = 1;
        info.pPushConstantRanges = &push;
        VkPipelineLayout raw = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreatePipelineLayout(ctx.device(), &info, nullptr, &raw));
        return UniquePipelineLayout(ctx.device(), raw);
    }

    Result<VkDescriptorSet> allocateSet(VkDescriptorSetLayout layout) {
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = descriptorPool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &layout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        TEXMAP_VK(vkAllocateDescriptorSets(ctx.device(), &alloc, &set));
        return set;
    }

    Status buildDescriptors() {
        std::vector<VkDescriptorSetLayoutBinding> bindings = {
            {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kStages, nullptr},
            {gpu::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kStages, nullptr},
        };
        if (noiseTables.buffer)
            bindings.push_back(
                {gpu::kBindingNoiseTables, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kStages, nullptr});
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

        // Set 1 (a material's own texture) exists only when some material has one.
        if (!baked.empty() || !textures.empty()) {
            TEXMAP_TRY_ASSIGN(bakedReadLayout,
                              makeSetLayout({{gpu::kBindingMaterialTexture,
                                              VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                              VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}));
            TEXMAP_TRY_ASSIGN(pipelineLayout, makePipelineLayout({rawLayout, bakedReadLayout}));
        } else {
            TEXMAP_TRY_ASSIGN(pipelineLayout, makePipelineLayout({rawLayout}));
        }
        if (!baked.empty()) {
            TEXMAP_TRY_ASSIGN(
                bakedWriteLayout,
                makeSetLayout({{gpu::kBindingBakedField, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
                                VK_SHADER_STAGE_COMPUTE_BIT, nullptr}}));
            TEXMAP_TRY_ASSIGN(bakePipelineLayout,
                              makePipelineLayout({rawLayout, bakedWriteLayout}));
        }

        const uint32_t bakedCount = uint32_t(baked.size()),
                       textureCount = uint32_t(textures.size());
        std::vector<VkDescriptorPoolSize> sizes = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
        if (environment || bakedCount || textureCount)
            sizes.push_back(
                {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1 + bakedCount + textureCount});
        if (bakedCount) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, bakedCount});
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1 + 2 * bakedCount + textureCount;
        poolInfo.poolSizeCount = uint32_t(sizes.size());
        poolInfo.pPoolSizes = sizes.data();
        VkDescriptorPool rawPool = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateDescriptorPool(ctx.device(), &poolInfo, nullptr, &rawPool));
        descriptorPool = UniqueDescriptorPool(ctx.device(), rawPool);
        TEXMAP_TRY_ASSIGN(descriptorSet, allocateSet(rawLayout));

        const VkDescriptorBufferInfo frameInfo{frameUniforms.buffer, 0, VK_WHOLE_SIZE};
        const VkDescriptorBufferInfo materialInfo{materials.buffer, 0, VK_WHOLE_SIZE};
        const VkDescriptorBufferInfo noiseInfo{noiseTables.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorImageInfo envInfo{};
        std::vector<VkWriteDescriptorSet> writes = {
            descriptorWrite(descriptorSet, gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                            &frameInfo, nullptr),
            descriptorWrite(descriptorSet, gpu::kBindingMaterials,
                            VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &materialInfo, nullptr)};
        if (noiseTables.buffer)
            writes.push_back(descriptorWrite(descriptorSet, gpu::kBindingNoiseTables,
                                             VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &noiseInfo,
                                             nullptr));
        std::vector<VkDescriptorImageInfo> bakedInfos;
        bakedInfos.reserve(2 * baked.size() + textures.size());
        for (MaterialTexture& t : textures) {
            TEXMAP_TRY_ASSIGN(t.set, allocateSet(bakedReadLayout));
            bakedInfos.push_back(
                {t.sampler, t.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            writes.push_back(descriptorWrite(t.set, gpu::kBindingMaterialTexture,
                                             VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr,
                                             &bakedInfos.back()));
        }
        for (BakedField& f : baked) {
            TEXMAP_TRY_ASSIGN(f.readSet, allocateSet(bakedReadLayout));
            TEXMAP_TRY_ASSIGN(f.writeSet, allocateSet(bakedWriteLayout));
            bakedInfos.push_back(
                {bakedSampler, f.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            writes.push_back(descriptorWrite(f.readSet, gpu::kBindingBakedField,
                                             VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr,
                                             &bakedInfos.back()));
            bakedInfos.push_back({VK_NULL_HANDLE, f.image.view, VK_IMAGE_LAYOUT_GENERAL});
            writes.push_back(descriptorWrite(f.writeSet, gpu::kBindingBakedField,
                                             VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, nullptr,
                                             &bakedInfos.back()));
        }
        if (environment) {
            envInfo = {environmentSampler, environment->view,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            writes.push_back(descriptorWrite(descriptorSet, gpu::kBindingEnvironment,
                                             VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr,
                                             &envInfo));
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
                const MaterialKind* materialKind = findMaterialKind(kind);
                // Variants that share their defines share one fragment shader.
                std::map<std::map<std::string, std::string>, std::vector<uint32_t>> fragments;
                for (uint32_t variant : variants) {
                    const auto defines = materialKind->shaderDefines(variant);
                    auto found = fragments.find(defines);
                    if (found == fragments.end()) {
                        std::string label = "surface.frag.glsl + " + materialFile;
                        for (const auto& [name, value] : defines) label += " + " + name;
                        TEXMAP_TRY_ASSIGN(std::vector<uint32_t> spirv,
                                          shader({"surface.frag.glsl",
                                                  ShaderStage::Fragment,
                                                  defines,
                                                  {{"texmap/material.glsl", materialFile}}},
                                                 label));
                        found = fragments.emplace(defines, std::move(spirv)).first;
                    }
                }
                for (uint32_t variant : variants) {
                    GraphicsPipelineDesc desc;
                    desc.vertexSpirv = &vertex;
                    desc.fragmentSpirv = &fragments.at(materialKind->shaderDefines(variant));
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
        for (const BakedField& f : baked) {
            const MaterialDesc& m = scene.materials[f.material];
            const uint32_t variant = findMaterialKind(m.kind)->variant(m);
            bool have = false;
            for (const auto& [key, pipeline] : bakePipelines)
                have = have || key == std::make_pair(m.kind, variant);
            if (have) continue;
            const std::string materialFile = "materials/" + m.kind + ".glsl";
            TEXMAP_TRY_ASSIGN(std::vector<uint32_t> compute,
                              shader({"bake_field.comp.glsl",
                                      ShaderStage::Compute,
                                      {},
                                      {{"texmap/material.glsl", materialFile}}},
                                     "bake_field.comp.glsl + " + materialFile));
            TEXMAP_TRY_ASSIGN(UniquePipeline pipeline,
                              createComputePipeline(ctx, compute, bakePipelineLayout, {variant}));
            record(BuiltKind::ComputePipeline, "bake/" + m.kind,
                   "variant " + findMaterialKind(m.kind)->variantName(variant));
            bakePipelines.emplace_back(std::make_pair(m.kind, variant), std::move(pipeline));
        }
        VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
        queryInfo.queryCount = 3;
        VkQueryPool pool = VK_NULL_HANDLE;
        TEXMAP_VK(vkCreateQueryPool(ctx.device(), &queryInfo, nullptr, &pool));
        timestamps = UniqueQueryPool(ctx.device(), pool);
        return Ok{};
    }

    // All bakes in one submission: one dispatch per baked material, 8x8x1 invocations a group.
    Status runBakes() {
        if (baked.empty()) return Ok{};
        TEXMAP_TRY_ASSIGN(VkCommandBuffer cmd, ctx.beginCommands());
        for (BakedField& f : baked) {
            transitionImage(cmd, f.image, VK_IMAGE_LAYOUT_GENERAL);
            const MaterialDesc& m = scene.materials[f.material];
            const std::pair<std::string, uint32_t> key{m.kind,
                                                       findMaterialKind(m.kind)->variant(m)};
            for (const auto& [k, pipeline] : bakePipelines)
                if (k == key) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            const VkDescriptorSet sets[2] = {descriptorSet, f.writeSet};
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, bakePipelineLayout, 0, 2,
                                    sets, 0, nullptr);
            gpu::ObjectConstants constants{};
            constants.indices = glm::uvec4(uint32_t(f.material), 0, 0, 0);
            vkCmdPushConstants(cmd, bakePipelineLayout, kStages, 0, sizeof constants, &constants);
            const uint32_t n = f.image.desc.width;
            vkCmdDispatch(cmd, (n + 7) / 8, (n + 7) / 8, n);
            transitionImage(cmd, f.image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        }
        return ctx.submitAndWait(cmd);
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
            vkCmdPushConstants(cmd, pipelineLayout, kStages, 0, sizeof none, &none);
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
            for (const BakedField& f : baked)
                if (f.material == o.material)
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 1,
                                            1, &f.readSet, 0, nullptr);
            for (const MaterialTexture& t : textures)
                if (t.material == o.material)
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 1,
                                            1, &t.set, 0, nullptr);
            gpu::ObjectConstants constants{};
            const glm::dmat4 modelView = view * o.model;
            constants.modelView = glm::mat4(modelView);
            const glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(modelView));
            for (int c = 0; c < 3; ++c)
                constants.normalColumns[c] = glm::vec4(glm::vec3(normalMatrix[c]), 0.0f);
            constants.indices = glm::uvec4(uint32_t(o.material), 0, 0, 0);
            vkCmdPushConstants(cmd, pipelineLayout, kStages, 0, sizeof constants, &constants);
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
    if (renderer->features_.noiseTables) TEXMAP_TRY(r.buildNoiseTables());
    if (renderer->features_.environmentImage) TEXMAP_TRY(r.buildEnvironment());
    if (renderer->features_.textures3D) TEXMAP_TRY(r.buildBakedImages());
    if (renderer->features_.textures2D || renderer->features_.textures3D)
        TEXMAP_TRY(r.buildTextures());
    TEXMAP_TRY(r.buildDescriptors());
    TEXMAP_TRY(r.buildPipelines(renderer->features_));
    TEXMAP_TRY(r.runBakes());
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
    // Volumes also use 3D textures, so ask the renderer whether it baked anything.
    if (impl_->baked.empty())
        out.push_back({"noise bake pass (compute)", "no material bakes its noise"});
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
    hostReadBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);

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
    std::memcpy(frame.rgba.data(), r.target->readback.mapped,
                frame.rgba.size() * sizeof(glm::vec4));
    if (k > 1) return downsample(frame, k);
    return frame;
}

}  // namespace texmap
