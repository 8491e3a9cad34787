// isClosedOutward against meshes whose answer is known by construction.
#include "closed_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "flat_soup.h"

namespace texmap {
namespace {

Mesh reversed(Mesh m) {
    for (size_t t = 0; t < m.triangleCount(); ++t)
        std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
    return m;
}

TEST(ClosedMesh, TheBuiltInSolidsAreClosedAndFaceOut) {
    EXPECT_TRUE(isClosedOutward(makeCube()));           // split per face: closed by position
    EXPECT_TRUE(isClosedOutward(makeUvSphere(8, 16)));  // seam and pole copies welded
    EXPECT_TRUE(isClosedOutward(makeUvSphere(3, 4)));
    EXPECT_TRUE(isClosedOutward(flatSoup(makeUvSphere(8, 16))));  // three vertices a triangle
}

TEST(ClosedMesh, OpenInvertedOrFoldedMeshesAreNot) {
    EXPECT_FALSE(isClosedOutward(makePlane(4)));  // open
    Mesh holed = makeCube();
    holed.indices.resize(holed.indices.size() - 3);  // one triangle missing
    EXPECT_FALSE(isClosedOutward(holed));
    EXPECT_FALSE(isClosedOutward(reversed(makeCube())));  // closed, but facing in
    EXPECT_FALSE(isClosedOutward(reversed(makeUvSphere(8, 16))));
    Mesh doubled = makeCube();  // every triangle twice: each directed edge used twice
    doubled.indices.insert(doubled.indices.end(), doubled.indices.begin(), doubled.indices.end());
    EXPECT_FALSE(isClosedOutward(doubled));
    EXPECT_FALSE(isClosedOutward(Mesh{}));
}

TEST(ClosedMesh, DegenerateTrianglesAreIgnored) {
    Mesh m = makeCube();
    m.indices.insert(m.indices.end(), {0, 0, 1});  // zero area, an index repeated
    EXPECT_TRUE(isClosedOutward(m));
}

TEST(ClosedMesh, BoxIsTheVertexBounds) {
    const MeshBox b = meshBox(makeCube());
    EXPECT_EQ(b.lo, glm::dvec3(-1.0));
    EXPECT_EQ(b.hi, glm::dvec3(1.0));
}

}  // namespace
}  // namespace texmap
