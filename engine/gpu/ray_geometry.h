// The scene's geometry as the compute path's rays see it (shaders/common/ray_scene.glsl): every
// distinct triangle mesh once, as a BVH built on the host (core/bvh_build.h, binned SAH) with its
// triangles in leaf order, in storage buffers; the built-in sphere and plane as their exact
// shapes, without triangles. Each frame the objects are placed in view space (object to view
// computed in double, so an object far from the world origin keeps float32 precision near the
// camera) and a small tree over their view-space boxes is rebuilt. The ray-cast feature and the
// ray probe (the watertightness test) use it.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/bvh_build.h"
#include "core/scene.h"
#include "descriptor_writer.h"
#include "pass_layout.h"
#include "resources.h"

namespace texmap {

struct RayGeometryStats {
    size_t meshes = 0;     // distinct triangle meshes with a tree
    size_t triangles = 0;  // in those trees
    size_t nodes = 0;
    int maxDepth = 0;
    size_t bytes = 0;      // the mesh trees' nodes and triangles on the GPU
    double buildMs = 0.0;  // host time of the trees' builds
    size_t instances = 0;  // objects placed each frame (the ones with something to hit)
};

class RayGeometry {
  public:
    // `queueOfMaterial`: the shade queue of each scene material (RayInstance.shading.y).
    static Result<std::unique_ptr<RayGeometry>> create(Context& ctx, const Scene& scene,
                                                       const std::vector<uint32_t>& queueOfMaterial,
                                                       const BvhBuildOptions& options = {});

    // Places the instances for world-to-view `view` and rebuilds the tree over them, in the
    // host-visible buffers (the previous frame's commands must have completed).
    void place(const glm::dmat4& view);

    uint32_t instanceCount() const { return uint32_t(instances_.size()); }
    const RayGeometryStats& stats() const { return stats_; }
    // The set-0 bindings kBindingRayInstances .. kBindingRayTriangleShading and
    // kBindingRayTriangleTangents, and their writes.
    static std::vector<BindingDesc> bindings(VkShaderStageFlags stages);
    void write(DescriptorWriter& writer, VkDescriptorSet set) const;

  private:
    struct Instance {
        size_t object = 0;
        uint32_t shape = 0;
        uint32_t root = 0;
        BvhBox objectBox;
        glm::dmat4 model{1.0};
        uint32_t material = 0, queue = 0;
        bool tangents = false;  // a bumped material on a triangle mesh: its tangents are read
    };
    Status uploadMeshes(Context& ctx, const Scene& scene, const BvhBuildOptions& options);

    std::vector<Instance> instances_;
    Buffer instanceBuffer_, topNodes_, meshNodes_, triangles_, shading_, tangents_;
    RayGeometryStats stats_;
};

}  // namespace texmap
