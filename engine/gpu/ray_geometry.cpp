#include "ray_geometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>
#include <map>
#include <set>

#include "../../shaders/shared/gpu_types.h"
#include "core/tangents.h"

namespace texmap {

namespace {

gpu::RayBvhNode gpuNode(const BvhBuildNode& n, uint32_t childOffset, uint32_t primitiveOffset) {
    gpu::RayBvhNode g;
    g.boundsMin = glm::vec4(n.box.lo, 0.0f);
    g.boundsMax = glm::vec4(n.box.hi, 0.0f);
    g.links =
        glm::uvec4(n.leaf() ? n.first + primitiveOffset : n.first + childOffset, n.count, 0, 0);
    return g;
}

template <typename T>
Result<Buffer> storageBuffer(Context& ctx, const std::vector<T>& data, size_t minimumCount,
                             const std::string& label) {
    std::vector<T> padded = data;
    if (padded.size() < minimumCount) padded.resize(minimumCount);  // no zero-sized buffer
    return createBufferWithData(ctx, padded.data(), padded.size() * sizeof(T),
                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, label);
}

// The object-space box of what an instance's rays are tested against.
BvhBox shapeBox(MeshShape shape) {
    BvhBox b;
    b.grow(glm::vec3(-1.0f, shape == MeshShape::Plane ? 0.0f : -1.0f, -1.0f));
    b.grow(glm::vec3(1.0f, shape == MeshShape::Plane ? 0.0f : 1.0f, 1.0f));
    return b;
}

// The view-space box of an object box under `m`, widened by 2^-16 of its size and distance so
// that the float32 rays tested in object space are never rejected by rounding here.
BvhBox viewBox(const BvhBox& box, const glm::dmat4& m) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                                (c & 4) ? box.hi.z : box.lo.z);
        const glm::dvec3 p = glm::dvec3(m * glm::dvec4(corner, 1.0));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::dvec3 reach = glm::max(glm::abs(lo), glm::abs(hi));
    const double pad =
        std::ldexp(std::max({reach.x, reach.y, reach.z}) + glm::length(hi - lo), -16);
    BvhBox out;
    out.lo = glm::vec3(lo - pad);
    out.hi = glm::vec3(hi + pad);
    return out;
}

}  // namespace

Status RayGeometry::uploadMeshes(Context& ctx, const Scene& scene, const BvhBuildOptions& options) {
    std::vector<gpu::RayBvhNode> nodes;
    std::vector<gpu::RayTriangle> triangles;
    std::vector<gpu::RayTriangleShading> shading;
    std::vector<gpu::RayTriangleTangents> tangents;
    std::map<const Mesh*, std::pair<uint32_t, BvhBox>> roots;
    // The tangent frames only for the meshes a bumped material lies on (leave out what the scene
    // does not need); the buffer then runs parallel to the triangles, zero for the other meshes.
    std::set<const Mesh*> tangentMeshes;
    for (const Instance& inst : instances_)
        if (inst.tangents) tangentMeshes.insert(scene.objects[inst.object].mesh.get());
    const auto start = std::chrono::steady_clock::now();
    for (Instance& inst : instances_) {
        const Mesh& mesh = *scene.objects[inst.object].mesh;
        if (inst.shape != gpu::kShapeTriangles) continue;
        if (auto found = roots.find(&mesh); found != roots.end()) {
            inst.root = found->second.first;
            inst.objectBox = found->second.second;
            continue;
        }
        const BuiltBvh bvh = buildBvh(triangleBoxes(mesh), options);
        if (bvh.depth > int(gpu::kRayStackSize))
            return makeError(mesh.name + ": its BVH is " + std::to_string(bvh.depth) +
                             " levels deep, more than the traversal stack's " +
                             std::to_string(gpu::kRayStackSize));
        const uint32_t nodeOffset = uint32_t(nodes.size()), triOffset = uint32_t(triangles.size());
        for (const BvhBuildNode& n : bvh.nodes) nodes.push_back(gpuNode(n, nodeOffset, triOffset));
        const std::vector<glm::vec4> meshFrames =
            tangentMeshes.count(&mesh) ? meshTangents(mesh) : std::vector<glm::vec4>();
        for (uint32_t t : bvh.order) {
            const uint32_t* idx = &mesh.indices[3 * size_t(t)];
            gpu::RayTriangle tri;
            gpu::RayTriangleShading sh;
            glm::vec4* p[3] = {&tri.p0, &tri.p1, &tri.p2};
            glm::vec4* n[3] = {&sh.n0, &sh.n1, &sh.n2};
            for (int c = 0; c < 3; ++c) {
                const glm::vec2 uv = idx[c] < mesh.uvs.size() ? mesh.uvs[idx[c]] : glm::vec2(0.0f);
                *p[c] = glm::vec4(mesh.positions[idx[c]], 0.0f);
                *n[c] = glm::vec4(mesh.normals[idx[c]], uv.x);
                sh.v[c] = uv.y;
            }
            sh.v.w = 0.0f;
            triangles.push_back(tri);
            shading.push_back(sh);
            if (tangentMeshes.empty()) continue;
            gpu::RayTriangleTangents frames{};
            if (!meshFrames.empty()) {
                frames.t0 = meshFrames[idx[0]];
                frames.t1 = meshFrames[idx[1]];
                frames.t2 = meshFrames[idx[2]];
            }
            tangents.push_back(frames);
        }
        inst.root = nodeOffset;
        inst.objectBox = bvh.nodes[0].box;
        roots[&mesh] = {nodeOffset, inst.objectBox};
        stats_.meshes += 1;
        stats_.maxDepth = std::max(stats_.maxDepth, bvh.depth);
    }
    stats_.buildMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.triangles = triangles.size();
    stats_.nodes = nodes.size();
    stats_.bytes = nodes.size() * sizeof(gpu::RayBvhNode) +
                   triangles.size() * (sizeof(gpu::RayTriangle) + sizeof(gpu::RayTriangleShading)) +
                   tangents.size() * sizeof(gpu::RayTriangleTangents);
    TEXMAP_TRY_ASSIGN(meshNodes_, storageBuffer(ctx, nodes, 1, "ray mesh BVH nodes"));
    ctx.objects().describe(meshNodes_.buffer.serial(),
                           std::to_string(stats_.meshes) + " meshes, " +
                               std::to_string(nodes.size()) +
                               " nodes (binned SAH), depth <= " + std::to_string(stats_.maxDepth));
    TEXMAP_TRY_ASSIGN(triangles_, storageBuffer(ctx, triangles, 1, "ray triangles"));
    ctx.objects().describe(triangles_.buffer.serial(),
                           std::to_string(triangles.size()) + " triangles in leaf order");
    TEXMAP_TRY_ASSIGN(shading_, storageBuffer(ctx, shading, 1, "ray triangle normals and UVs"));
    if (tangents.empty()) return Ok{};  // write() binds another buffer there; nothing reads it
    TEXMAP_TRY_ASSIGN(tangents_, storageBuffer(ctx, tangents, 1, "ray triangle tangent frames"));
    ctx.objects().describe(tangents_.buffer.serial(),
                           std::to_string(tangents.size()) +
                               " triangles' corner tangents (meshes under a bumped material)");
    return Ok{};
}

Result<std::unique_ptr<RayGeometry>> RayGeometry::create(
    Context& ctx, const Scene& scene, const std::vector<uint32_t>& queueOfMaterial,
    const BvhBuildOptions& options) {
    auto g = std::unique_ptr<RayGeometry>(new RayGeometry());
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const Mesh& mesh = *object.mesh;
        Instance inst;
        inst.object = o;
        inst.model = object.model;
        // (A probe's scene may have no materials: the default options then.)
        const SurfaceOptions surface = object.material < scene.materials.size()
                                           ? scene.materials[object.material].surface
                                           : SurfaceOptions{};
        // Gouraud lights a mesh's vertices, so a Gouraud sphere or plane is ray-cast as the
        // triangles it tessellates (as the reference's exact-shape option does).
        const bool exact = surface.shading != ShadingRate::PerVertex;
        inst.shape = exact && mesh.shape == MeshShape::Sphere  ? gpu::kShapeSphere
                     : exact && mesh.shape == MeshShape::Plane ? gpu::kShapePlane
                                                               : gpu::kShapeTriangles;
        inst.tangents =
            inst.shape == gpu::kShapeTriangles && surface.bump.source != BumpSource::None;
        if (inst.shape == gpu::kShapeTriangles && mesh.triangleCount() == 0) continue;
        if (inst.shape != gpu::kShapeTriangles) inst.objectBox = shapeBox(mesh.shape);
        inst.material = uint32_t(object.material);
        inst.queue =
            object.material < queueOfMaterial.size() ? queueOfMaterial[object.material] : 0u;
        g->instances_.push_back(inst);
    }
    TEXMAP_TRY(g->uploadMeshes(ctx, scene, options));
    g->stats_.instances = g->instances_.size();
    const size_t n = std::max<size_t>(g->instances_.size(), 1);
    TEXMAP_TRY_ASSIGN(g->instanceBuffer_,
                      createBuffer(ctx, n * sizeof(gpu::RayInstance),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "ray instances"));
    ctx.objects().describe(
        g->instanceBuffer_.buffer.serial(),
        std::to_string(g->instances_.size()) + " objects placed in view space each frame");
    TEXMAP_TRY_ASSIGN(g->topNodes_,
                      createBuffer(ctx, 2 * n * sizeof(gpu::RayBvhNode),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "ray instance BVH nodes"));
    g->place(glm::dmat4(1.0));
    return g;
}

void RayGeometry::place(const glm::dmat4& view) {
    std::vector<BvhBox> boxes;
    boxes.reserve(instances_.size());
    for (const Instance& inst : instances_)
        boxes.push_back(viewBox(inst.objectBox, view * inst.model));
    const BuiltBvh top = buildBvh(boxes);
    auto* nodes = static_cast<gpu::RayBvhNode*>(topNodes_.mapped);
    for (size_t i = 0; i < top.nodes.size() && !instances_.empty(); ++i)
        nodes[i] = gpuNode(top.nodes[i], 0, 0);
    auto* out = static_cast<gpu::RayInstance*>(instanceBuffer_.mapped);
    for (size_t i = 0; i < top.order.size(); ++i) {
        const Instance& inst = instances_[top.order[i]];
        const glm::dmat4 toView = view * inst.model;
        const glm::dmat3 normal = glm::inverseTranspose(glm::dmat3(toView));
        gpu::RayInstance r{};
        r.objectToView = glm::mat4(toView);
        r.viewToObject = glm::mat4(glm::inverse(toView));
        for (int c = 0; c < 3; ++c) r.normalColumns[c] = glm::vec4(glm::vec3(normal[c]), 0.0f);
        r.boundsMin = glm::vec4(boxes[top.order[i]].lo, 0.0f);
        r.boundsMax = glm::vec4(boxes[top.order[i]].hi, 0.0f);
        r.geometry = glm::uvec4(inst.shape, inst.root, uint32_t(inst.object), 0);
        r.shading = glm::uvec4(inst.material, inst.queue, inst.tangents ? 1u : 0u, 0);
        out[i] = r;
    }
}

std::vector<BindingDesc> RayGeometry::bindings(VkShaderStageFlags stages) {
    const VkDescriptorType s = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    return {{gpu::kBindingRayInstances, s, stages},
            {gpu::kBindingRayTopNodes, s, stages},
            {gpu::kBindingRayMeshNodes, s, stages},
            {gpu::kBindingRayTriangles, s, stages},
            {gpu::kBindingRayTriangleShading, s, stages},
            {gpu::kBindingRayTriangleTangents, s, stages}};
}

void RayGeometry::write(DescriptorWriter& w, VkDescriptorSet set) const {
    const VkDescriptorType s = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.buffer(set, gpu::kBindingRayInstances, s, instanceBuffer_.buffer);
    w.buffer(set, gpu::kBindingRayTopNodes, s, topNodes_.buffer);
    w.buffer(set, gpu::kBindingRayMeshNodes, s, meshNodes_.buffer);
    w.buffer(set, gpu::kBindingRayTriangles, s, triangles_.buffer);
    w.buffer(set, gpu::kBindingRayTriangleShading, s, shading_.buffer);
    // Without a bumped triangle mesh no shader reads the tangents (RayInstance.shading.z is 0
    // everywhere), but the binding must hold a buffer: the shading buffer serves.
    w.buffer(set, gpu::kBindingRayTriangleTangents, s,
             tangents_.buffer ? VkBuffer(tangents_.buffer) : VkBuffer(shading_.buffer));
}

}  // namespace texmap
