// The reference's closest hit with the exact-shape option (Options::exactShapes): the BVH's
// triangles, then every exact sphere and plane in its object space (exact_shapes.h), the nearest
// winning; ties go to the smaller object index, as the BVH breaks them.
#include <limits>

#include "exact_shapes.h"
#include "reference.h"

namespace texmap::reference {

namespace {

// The tangent triangle of this thread's last exact hit (Tracer::hitMesh), kept so that shading a
// sample allocates nothing.
thread_local Mesh tangentMesh;

}  // namespace

Options computePathOptions(Options options) {
    options.exactShapes = true;
    options.footprint = FootprintRule::RayDifferentials;
    return options;
}

std::optional<RayHit> Tracer::closestHit(const glm::dvec3& direction, double tMin) const {
    std::optional<RayHit> hit =
        bvh_->intersect(camera_.position, direction, tMin, camera_.farPlane);
    uint32_t exactObject = std::numeric_limits<uint32_t>::max();
    glm::dvec3 exactPoint(0.0);  // object space
    for (uint32_t o : exactObjects_) {
        const Object& object = objects_[o];
        const glm::dmat4 toObject = glm::inverse(object.model);
        const glm::dvec3 origin = glm::dvec3(toObject * glm::dvec4(camera_.position, 1.0));
        const glm::dvec3 d = object.inverseLinear * direction;
        const double tMax = hit ? hit->t : camera_.farPlane;
        const std::optional<double> t = intersectShape(object.exact, origin, d, tMin, tMax);
        if (!t || (hit && *t == hit->t && hit->object < o)) continue;
        hit = RayHit{*t, glm::dvec3(1.0, 0.0, 0.0), o, 0};
        exactObject = o;
        exactPoint = origin + *t * d;
    }
    if (hit && hit->object == exactObject)
        tangentTriangle(shapeSurface(objects_[exactObject].exact, exactPoint), tangentMesh);
    return hit;
}

const Mesh& Tracer::hitMesh(const RayHit& hit) const {
    const Object& object = objects_[hit.object];
    return object.exact != MeshShape::Triangles ? tangentMesh : *object.mesh;
}

}  // namespace texmap::reference
