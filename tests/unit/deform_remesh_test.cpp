// What a remeshing changed, by cell: the final self-intersection check of the deformation
// covers the faces there, so a changed face missed here is a fold that reaches the CSG.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "stages/deform_remesh.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

int marked(const std::vector<uint8_t>& marks) { return std::accumulate(marks.begin(), marks.end(), 0); }

// Two triangles in a 4x4x4 grid of unit cells: ABC in the bottom layer (its box meets the
// 3x3 cells x, y in 0..2 of z = 0), DEF in the top layer.
TriMesh two_faces() {
  TriMesh m;
  m.vertices = {{0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}, {0.5, 2.5, 0.5}, {1.5, 1.5, 3.5}, {3.5, 1.5, 3.5}, {1.5, 3.5, 3.5}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

TEST(MarkNewFaces, TheSameFacesRenumberedAreNotNew) {
  const GridSpec spec = test::unit_grid(4, 4, 4);
  const TriMesh before = two_faces();
  TriMesh after;  // vertices in another order, faces too, each starting at another corner
  after.vertices = {before.vertices[5], before.vertices[4], before.vertices[3],
                    before.vertices[2], before.vertices[1], before.vertices[0]};
  after.triangles = {{1, 0, 2}, {4, 3, 5}};  // DEF as E F D, ABC as B C A
  std::vector<uint8_t> marks(size_t(spec.cell_count()), 0);
  detail::mark_new_faces(before, after, spec, marks);
  EXPECT_EQ(marked(marks), 0);
}

TEST(MarkNewFaces, ASplitFaceMarksItsCellsOnly) {
  const GridSpec spec = test::unit_grid(4, 4, 4);
  const TriMesh before = two_faces();
  TriMesh after = before;  // ABC split at its centroid G; DEF as it was
  after.vertices.push_back((before.vertices[0] + before.vertices[1] + before.vertices[2]) * (1.0 / 3));
  after.triangles = {{3, 4, 5}, {0, 1, 6}, {1, 2, 6}, {2, 0, 6}};
  std::vector<uint8_t> marks(size_t(spec.cell_count()), 0);
  detail::mark_new_faces(before, after, spec, marks);
  EXPECT_EQ(marked(marks), 9);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_TRUE(marks[size_t(spec.cell_index(x, y, 0))]) << x << " " << y;
}

TEST(MarkNewFaces, AFlippedOrMovedFaceIsNew) {
  const GridSpec spec = test::unit_grid(4, 4, 4);
  const TriMesh before = two_faces();
  // DEF's box meets the 3x3 cells x, y in 1..3 of z = 3.
  TriMesh flipped = before;
  flipped.triangles[1] = {3, 5, 4};
  std::vector<uint8_t> marks(size_t(spec.cell_count()), 0);
  detail::mark_new_faces(before, flipped, spec, marks);
  EXPECT_EQ(marked(marks), 9);
  EXPECT_TRUE(marks[size_t(spec.cell_index(3, 3, 3))]);
  EXPECT_FALSE(marks[size_t(spec.cell_index(0, 0, 0))]);
  // A vertex moved by far less than a cell: the face is another face.
  TriMesh moved = before;
  moved.vertices[3].x += 1e-9;
  std::fill(marks.begin(), marks.end(), 0);
  detail::mark_new_faces(before, moved, spec, marks);
  EXPECT_EQ(marked(marks), 9);
  EXPECT_FALSE(marks[size_t(spec.cell_index(0, 0, 0))]);
}

}  // namespace
}  // namespace interlock
