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
  g.cells[2] = partial(0.45f, 0.5f);  // boundary: volume below 0.6 (and too empty to bridge 0 and 3)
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

TEST(ClassifyVoxels, BridgesJoinInternalRegionsThatMeetOnlyAtAnEdge) {
  // Five rows along x (z = 0, 2, 4, 6, 8; empty rows between), each F ? F, and one F ? _.
  // Only a half-full middle voxel with strong faces to both full voxels and no tiny face
  // is a bridge; each row's full voxels are separate internal regions without it.
  VoxelGrid g;
  g.spec.dims = {3, 1, 9};
  g.cells.resize(27);
  auto at = [&](int x, int z) -> VoxelShape& { return g.cells[size_t(g.spec.cell_index(x, 0, z))]; };
  for (int z = 0; z <= 8; z += 2) at(0, z) = at(2, z) = full();
  at(1, 0) = partial(0.55f, 0.5f);  // bridge
  at(1, 2) = partial(0.45f, 0.5f);  // too empty
  at(1, 4) = partial(0.55f, 0.2f);  // faces of normal strength only
  at(1, 6) = partial(0.55f, 0.5f);
  at(1, 6).contact[kPosY] = 0.03f;  // a tiny face
  at(1, 8) = partial(0.55f, 0.5f);  // strong, half full, but at(2, 8) is empty: one region
  at(2, 8) = VoxelShape{};
  VoxelClasses c = classify_voxels(g, {});
  EXPECT_EQ(c.roles[size_t(g.spec.cell_index(1, 0, 0))], CellRole::Internal);
  for (int z = 2; z <= 8; z += 2) EXPECT_EQ(c.roles[size_t(g.spec.cell_index(1, 0, z))], CellRole::Boundary) << z;
  EXPECT_EQ(c.bridges, 1);
  EXPECT_EQ(c.full, 9);
  EXPECT_EQ(c.internal, 10);
  EXPECT_EQ(c.boundary, 4);
  // The bridge is internal: no shape-graph edge starts at it.
  for (const ShapeEdge& e : c.shape_graph) EXPECT_NE(e.a, g.spec.cell_index(1, 0, 0));

  // A wall running diagonally: full voxels corner to corner, two half-full voxels at the
  // step. Both are found against the regions as first classified, so both join.
  VoxelGrid d;
  d.spec.dims = {2, 1, 2};
  d.cells.resize(4);
  d.cells[size_t(d.spec.cell_index(0, 0, 0))] = full();
  d.cells[size_t(d.spec.cell_index(1, 0, 1))] = full();
  d.cells[size_t(d.spec.cell_index(1, 0, 0))] = partial(0.5f, 0.3f);
  d.cells[size_t(d.spec.cell_index(0, 0, 1))] = partial(0.5f, 0.3f);
  VoxelClasses e = classify_voxels(d, {});
  EXPECT_EQ(e.bridges, 2);
  EXPECT_EQ(e.internal, 4);
  EXPECT_EQ(e.boundary, 0);
  // Without bridges (a minimum above every voxel) the step stays boundary.
  ClassifyOptions none;
  none.bridge_min_volume = 1.1;
  VoxelClasses f = classify_voxels(d, none);
  EXPECT_EQ(f.bridges, 0);
  EXPECT_EQ(f.internal, 2);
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
