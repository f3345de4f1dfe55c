// box_union_mesh.h — the boundary of a union of boxes on a rectilinear grid as one closed,
// 2-manifold triangle mesh (TOOLCHAIN.md 5.3; no geometry library needed).
//
// Boxes that touch only along an edge or at a corner are separated combinatorially: quads
// are glued across an edge only within one occupied cell when four of them meet there
// (6-connectivity of the solid), corners become the union-find classes of the glued quad
// corners, and a grid point that ends up as several vertices has each copy moved by
// `split_offset` towards the cells of its own fan (per axis, the sign of the sum of their
// octant directions: into the solid where solids touch, into its own cavity where two
// cavities touch), so the copies no longer touch. Everything else lies on the grid planes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "interlock/mesh.h"

namespace interlock::detail {

/// Occupancy of the cells of a rectilinear grid: planes[a] holds the n_a + 1 increasing
/// coordinates along axis a; occupied has n_x * n_y * n_z entries, x fastest.
struct RectilinearOccupancy {
  std::array<std::vector<double>, 3> planes;
  std::vector<uint8_t> occupied;
  std::array<int64_t, 3> dims() const {
    return {int64_t(planes[0].size()) - 1, int64_t(planes[1].size()) - 1, int64_t(planes[2].size()) - 1};
  }
};

struct BoxUnionMesh {
  TriMesh mesh;                      ///< outward, counter-clockwise; empty when nothing is occupied
  int64_t nonmanifold_edges = 0;     ///< grid edges where two cells met diagonally
  int64_t split_vertices = 0;        ///< vertex copies moved apart (beyond the first per point)
};

/// Precondition: split_offset is smaller than half of every cell's extent.
BoxUnionMesh build_box_union_mesh(const RectilinearOccupancy& grid, double split_offset);

}  // namespace interlock::detail
