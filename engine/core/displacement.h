// Displacement mapping's refined surface, the part both renderers share: which points of each
// triangle get a vertex and how they connect. The height and the move itself are each
// renderer's own (the GPU's shaders/common/displacement.glsl, the reference's
// engine/reference/displacement.h), written from the formula in core/surface_options.h.
//
// The refinement is the Vulkan spec's triangle tessellation ("Triangle Tessellation", equal
// spacing) with every outer and the inner level equal to L, so that the tessellation variant,
// the compute refinement and the reference place their vertices at the same barycentric points:
//   - each outer edge is split into L equal segments;
//   - ring k = 1, 2, ... (while L - 2k >= 0) is the triangle whose corner near corner i is
//     (1 - 4k / (3L)) e_i + (2k / (3L)) (e_j + e_l): the spec's "intersection of the lines
//     perpendicular to the two adjacent edges through the subdivision point nearest the corner",
//     which in the equilateral domain is that point (each ring's segments stay 1/L long, so the
//     offsets add up ring by ring); its edges are split into L - 2k segments; L - 2k = 0 is the
//     single point (1/3, 1/3, 1/3).
// The spec leaves the triangles between two rings to the implementation: here each side of the
// strip is a triangle at each end and quads split by diagonals mirrored about the side's middle.
// A renderer that triangulates the strips otherwise draws the same vertices with other
// diagonals (README, "Displacement mapping", says what that costs in the comparison).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "mesh.h"

namespace texmap {

// The level the spec's equal spacing uses for a requested one: clamped to [1, kMaxDisplacement
// Level] and rounded up to an integer; NaN and anything below 1 give 1 (the spec discards a
// patch whose outer level is <= 0 or NaN: clamping first is what keeps it from leaving a hole).
inline constexpr uint32_t kMaxDisplacementLevel = 64;  // every device's minimum
                                                       // maxTessellationGenerationLevel
uint32_t displacementLevel(double requested);

// One triangle's pattern at level L: barycentric points (first the corners e0, e1, e2, then the
// outer edges' inner points, edge s from corner s to corner s + 1 mod 3 in order, then the rings
// inwards) and triangles (indices into points, counter-clockwise as the corners are).
struct TessellationPattern {
    std::vector<glm::dvec3> points;
    std::vector<glm::uvec3> triangles;
};
TessellationPattern tessellationPattern(uint32_t level);
// The counts of the pattern, in closed form: points 3L + points(L - 2) (1 at L = 0, 3 at 1),
// triangles 6 (L - 1) + triangles(L - 2) (0 at L = 0, 1 at L = 1).
uint64_t patternPointCount(uint32_t level);
uint64_t patternTriangleCount(uint32_t level);

// A refined vertex: the weights of three base vertices (for a corner, one weight 1; for a point
// on an edge, the edge's two vertices, the lower index first, so the two triangles that share
// the edge describe it by the same record and it is one vertex with one position).
struct RefinedVertex {
    glm::uvec3 base{0};
    glm::dvec3 weights{0.0};
};

// The refined mesh's connectivity: vertices (each base vertex a triangle uses, then each edge's
// inner points once, then each triangle's interior points) and triangles (three indices each,
// the pattern's triangles of base triangle t in order, counter-clockwise as the base's), with
// `sourceTriangle` the base triangle each refined triangle came from (for its crease group).
struct RefinedTopology {
    std::vector<RefinedVertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<uint32_t> sourceTriangle;
};
RefinedTopology refineTopology(const Mesh& mesh, uint32_t level);

// What a refined mesh costs on the GPU: vertices (gpu::Vertex, 48 bytes), 32-bit indices, and the
// compute refinement's source records (16 + 16 bytes per vertex, freed after the pass).
struct RefinedSize {
    uint64_t vertices = 0, triangles = 0;
    uint64_t vertexBytes = 0, indexBytes = 0, sourceBytes = 0;
};
RefinedSize refinedSize(const RefinedTopology& topology);
// The same counts without building the topology (for `texmap explain` and the size check):
// vertices = the base vertices triangles use + (L - 1) per distinct edge + the pattern's interior
// points per triangle; triangles = the pattern's per triangle.
RefinedSize refinedSize(const Mesh& mesh, uint32_t level);

}  // namespace texmap
