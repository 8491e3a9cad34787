// Tracer::coveringPositions: the triangles that may cover a sample within the rasterizer's
// position error, found exactly instead of by a grid of samples.
//
// Why: the rasterizer snaps each vertex to 2^-subPixelPrecisionBits of a pixel (Vulkan,
// "Rasterization": "the vertex positions ... are snapped to the sub-pixel grid"), so a vertex may
// move by up to e per axis (the reference's positionTolerance h, which adds room for the float
// transform). A point of the snapped triangle is a convex combination of the moved vertices,
// sum b_i (v_i + d_i) = sum b_i v_i + sum b_i d_i with |d_i| <= e per axis, so it lies within e
// per axis of the unsnapped triangle; and moving every vertex by the same d reaches all of those.
// So the triangles that can cover a sample point p are exactly those whose projection meets the
// square [p - h, p + h]^2. A triangle thinner than h (a sliver) can pass between the 3x3 grid of
// the position rule's samples; one ray inside its part of the square finds its colour.
//
// Cracks: two triangles that share an edge endpoint for endpoint snap it alike, so no gap opens
// between them. Along an open edge (a mesh boundary, or a T-junction where one side's edge is
// split by a vertex the other lacks) each side snaps on its own, and a gap of up to 2e may open
// through which the surface behind shows. So where a traced point's triangle has an open edge
// whose projection meets the square, the next surface behind it along that ray is legal too
// (Tracer::openEdgeNear, traceBehind).
#include <algorithm>

#include "reference.h"

namespace texmap::reference {

namespace {

using Polygon = std::vector<glm::dvec3>;

// Sutherland-Hodgman: the part of a convex polygon where f(p) >= 0 (f affine along edges).
template <typename F>
Polygon clip(const Polygon& in, F f) {
    Polygon out;
    for (size_t i = 0; i < in.size(); ++i) {
        const glm::dvec3& a = in[i];
        const glm::dvec3& b = in[(i + 1) % in.size()];
        const double fa = f(a), fb = f(b);
        if (fa >= 0.0) out.push_back(a);
        if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
    }
    return out;
}

// Whether the segment a-b (image positions) meets the square [c - h, c + h]^2 (Liang-Barsky).
bool segmentMeetsSquare(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double h) {
    double t0 = 0.0, t1 = 1.0;
    const glm::dvec2 d = b - a;
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = c[axis] - h - a[axis], hi = c[axis] + h - a[axis];
        if (d[axis] == 0.0) {
            if (lo > 0.0 || hi < 0.0) return false;
            continue;
        }
        double ta = lo / d[axis], tb = hi / d[axis];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace

bool Tracer::openEdgeNear(uint32_t object, uint32_t triangle, double px, double py, int width,
                          int height, double h) const {
    if (object >= openEdges_.size() || triangle >= openEdges_[object].size()) return false;
    const uint8_t open = openEdges_[object][triangle];
    if (open == 0) return false;
    const Object& o = objects_[object];
    const Mesh& mesh = *o.mesh;
    const double aspect = double(width) / double(height);
    // A corner in camera space (x right, y up, z the view depth).
    const auto cameraSpace = [&](int corner) {
        const glm::dvec3 p = glm::dvec3(
            o.model *
            glm::dvec4(
                glm::dvec3(mesh.positions[mesh.indices[3 * size_t(triangle) + size_t(corner)]]),
                1.0));
        const glm::dvec3 r = p - camera_.position;
        return glm::dvec3(glm::dot(r, right_), glm::dot(r, up_), glm::dot(r, forward_));
    };
    const auto image = [&](const glm::dvec3& c) {
        return glm::dvec2(0.5 * (c.x / (c.z * tanHalfFovY_ * aspect) + 1.0) * width,
                          0.5 * (1.0 - c.y / (c.z * tanHalfFovY_)) * height);
    };
    for (int e = 0; e < 3; ++e) {
        if (!(open & (1u << e))) continue;
        glm::dvec3 a = cameraSpace(e), b = cameraSpace((e + 1) % 3);
        // The part in front of the near plane.
        const double za = a.z - camera_.nearPlane, zb = b.z - camera_.nearPlane;
        if (za < 0.0 && zb < 0.0) continue;
        if (za < 0.0) a = a + (za / (za - zb)) * (b - a);
        if (zb < 0.0) b = b + (zb / (zb - za)) * (a - b);
        if (segmentMeetsSquare(image(a), image(b), {px, py}, h)) return true;
    }
    return false;
}

std::vector<glm::dvec2> Tracer::coveringPositions(double px, double py, int width, int height,
                                                  double h) const {
    std::vector<glm::dvec2> out;
    if (!bvh_) return out;
    // The pyramid of rays through the square: four planes through the camera, each spanned by two
    // neighbouring corner rays (facing the centre ray), and the near plane.
    const glm::dvec3 o = camera_.position;
    const glm::dvec3 corners[4] = {
        rayDirection(px - h, py - h, width, height), rayDirection(px + h, py - h, width, height),
        rayDirection(px + h, py + h, width, height), rayDirection(px - h, py + h, width, height)};
    const glm::dvec3 centre = rayDirection(px, py, width, height);
    std::vector<Bvh::HalfSpace> pyramid;
    for (int i = 0; i < 4; ++i) {
        glm::dvec3 n = glm::cross(corners[i], corners[(i + 1) % 4]);
        if (glm::dot(n, centre) < 0.0) n = -n;
        pyramid.push_back({n, glm::dot(n, o)});
    }
    pyramid.push_back({forward_, glm::dot(forward_, o) + camera_.nearPlane});

    // Image position of a camera-space point (x right, y up, z the view depth > 0): the inverse
    // of rayDirection.
    const double aspect = double(width) / double(height);
    const auto image = [&](const glm::dvec3& c) {
        const double ndcX = c.x / (c.z * tanHalfFovY_ * aspect);
        const double ndcY = c.y / (c.z * tanHalfFovY_);
        return glm::dvec3(0.5 * (ndcX + 1.0) * width, 0.5 * (1.0 - ndcY) * height, 0.0);
    };
    for (const BvhTriangle& t : bvh_->trianglesNear(pyramid)) {
        Polygon camera;
        for (const glm::dvec3& v : {t.v0, t.v1, t.v2}) {
            const glm::dvec3 r = v - o;
            camera.push_back({glm::dot(r, right_), glm::dot(r, up_), glm::dot(r, forward_)});
        }
        camera = clip(camera, [&](const glm::dvec3& c) { return c.z - camera_.nearPlane; });
        if (camera.size() < 3) continue;
        Polygon screen;
        for (const glm::dvec3& c : camera) screen.push_back(image(c));
        screen = clip(screen, [&](const glm::dvec3& s) { return s.x - (px - h); });
        screen = clip(screen, [&](const glm::dvec3& s) { return (px + h) - s.x; });
        screen = clip(screen, [&](const glm::dvec3& s) { return s.y - (py - h); });
        screen = clip(screen, [&](const glm::dvec3& s) { return (py + h) - s.y; });
        if (screen.size() < 3) continue;
        glm::dvec3 mean(0.0);
        for (const glm::dvec3& s : screen) mean += s;
        mean /= double(screen.size());
        out.push_back({mean.x, mean.y});
    }
    return out;
}

}  // namespace texmap::reference
