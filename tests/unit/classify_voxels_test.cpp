// Internal/boundary rules and shape connection strengths on hand-made voxel grids.
#include <gtest/gtest.h>

#include "interlock/classify_voxels.h"

namespace interlock {
namespace {

VoxelShape full() {
  VoxelShape v;
  v.type = VoxelType::Full;
  v.volume = 1;
  v.components = 1;
  v.contact.fill(1);
  return v;
}

VoxelShape partial(float volume, float contact) {
  VoxelShape v;
  v.type = VoxelType::Partial;
  v.volume = volume;
  v.components = 1;
  v.contact.fill(contact);
  return v;
}

TEST(ClassifyVoxels, TheThreeRulesForPartialVoxels) {
  // A row of 6 cells along x: F P(0.7) P(0.5) | F P(0.7, a 0.03 face) | P(0.9, no full neighbour)
  VoxelGrid g;
  g.spec.dims = {8, 1, 1};
  g.cells.resize(8);
  g.cells[0] = full();
  g.cells[1] = partial(0.7f, 0.5f);   // internal: big, no thin face, full neighbour (0)
  g.cells[2] = partial(0.5f, 0.5f);   // boundary: volume below 0.6
  g.cells[3] = full();
  g.cells[4] = partial(0.7f, 0.5f);
  g.cells[4].contact[kPosY] = 0.03f;  // boundary: a tiny contact face
  // cell 5 empty
  g.cells[6] = partial(0.9f, 0.5f);   // boundary: no full neighbour
  g.cells[7] = partial(0.2f, 0.5f);
  g.cells[7].contact[kNegX] = 0.04f;
  VoxelClasses c = classify_voxels(g, {});
  EXPECT_EQ(c.roles[0], CellRole::Internal);
  EXPECT_EQ(c.roles[1], CellRole::Internal);
  EXPECT_EQ(c.roles[2], CellRole::Boundary);
  EXPECT_EQ(c.roles[3], CellRole::Internal);
  EXPECT_EQ(c.roles[4], CellRole::Boundary);
  EXPECT_EQ(c.roles[5], CellRole::Outside);
  EXPECT_EQ(c.roles[6], CellRole::Boundary);
  EXPECT_EQ(c.full, 2);
  EXPECT_EQ(c.internal, 3);
  EXPECT_EQ(c.boundary, 4);
  // Shape graph: boundary 2 - {1, 3}; 4 - {3}; 6 - {7}; 7 - {6} (once). Cell 4's +x face
  // meets the empty cell 5, cell 6's -x face too: no edges.
  ASSERT_EQ(c.shape_graph.size(), 4u);
  EXPECT_EQ(c.shape_graph[0].a, 2);  // ordered by (cell, direction): +x before -x
  EXPECT_EQ(c.shape_graph[0].b, 3);
  EXPECT_EQ(c.shape_graph[1].b, 1);
  EXPECT_EQ(c.shape_graph[3].a, 6);
  EXPECT_EQ(c.shape_graph[3].b, 7);
  EXPECT_EQ(c.shape_graph[3].strength, Connection::Strong);  // cell 6's +x contact 0.5
}

TEST(ClassifyVoxels, ConnectionStrengthBounds) {
  EXPECT_EQ(connection_of(0.0f), Connection::None);
  EXPECT_EQ(connection_of(0.01f), Connection::Weak);
  EXPECT_EQ(connection_of(0.05f), Connection::Weak);
  EXPECT_EQ(connection_of(0.051f), Connection::Normal);
  EXPECT_EQ(connection_of(0.25f), Connection::Normal);
  EXPECT_EQ(connection_of(0.26f), Connection::Strong);
  EXPECT_EQ(connection_of(1.0f), Connection::Strong);
}

}  // namespace
}  // namespace interlock
