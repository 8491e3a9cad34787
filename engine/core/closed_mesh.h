// Whether a mesh bounds a solid, with its triangles facing out: then, from any point outside it,
// the first surface a ray meets is a front face (it enters the solid there), so the rasterizer
// may skip back faces (texmap's surface pass does, for closed meshes wholly beyond the near
// plane: features/surfaces.cpp) without changing the picture either renderer makes.
#pragma once

#include <glm/glm.hpp>

#include "mesh.h"

namespace texmap {

// Closed and outward: after welding vertices closer than 1e-6 of the mesh's largest extent
// (seams and poles duplicate positions for their UVs), every directed edge a -> b of a
// non-degenerate triangle is used exactly once and its reverse b -> a exactly once (a closed,
// consistently oriented surface), and the signed volume sum p0 . (p1 x p2) / 6 is positive (the
// counter-clockwise side faces out). Any doubt (a weld that splits near a grid cell, an open
// edge, a non-manifold edge) answers false, which only costs speed.
bool isClosedOutward(const Mesh& mesh);

// The mesh's vertex bounds (object space).
struct MeshBox {
    glm::dvec3 lo{0.0}, hi{0.0};
};
MeshBox meshBox(const Mesh& mesh);

}  // namespace texmap
