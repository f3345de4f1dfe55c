// material_boxes.h — where the model's material lies inside each voxel, exactly: the
// bounding box of (model solid ∩ voxel), in mm. A part's finished size after CSG is
// bounded by the union of its voxels' boxes, which is what the build-volume test needs
// (a boundary voxel at a part's end is often half empty: counting whole voxels would
// reject parts that fit; paper Table 1 measures lengths of the printed parts).
//
// Exactness: the box of S = solid ∩ B (B a closed voxel) is attained on S's boundary, i.e.
// on the surface inside B (the triangles clipped to B) or on B's faces inside the solid;
// a face extreme that is not on the surface is a voxel corner inside the solid (lattice
// points, VoxelShape::corners). So box(S) = box(clipped triangles ∪ solid corners).
// A part's solid also reaches up to h/2 into empty neighbour voxels (part_solids.h);
// the material there (a sliver between sample points) is added to the neighbour's
// `reach` box, so the bound stays an upper bound.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "interlock/grid.h"
#include "interlock/mesh.h"

namespace interlock {

/// Axis-aligned box in mm; empty when lo > hi on an axis.
struct MaterialBox {
  Vec3 lo{1, 1, 1}, hi{0, 0, 0};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  // Inline: the part search unites boxes in its inner loops.
  void add(const Vec3& p) {
    if (empty()) {
      lo = hi = p;
      return;
    }
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  void add(const MaterialBox& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
  }
};

/// Per cell (x fastest): the bound of the material a part owning that cell can hold after
/// CSG: its own material box plus the material of empty neighbour voxels (26-neighbourhood)
/// within h/2 of it. Empty for cells without material.
std::vector<MaterialBox> material_reach_boxes(const TriMesh& model, const VoxelGrid& grid);

/// For the extraction (ExtractOptions::reach): per cell of `domain` (the internal voxels
/// the parts grow in), the box in voxel units of its own material and of the non-empty
/// voxels outside the domain nearest to it (breadth-first over faces that carry material,
/// ties to the first reached): the voxels expected to join its part when Algorithm 1
/// attaches them. Empty boxes elsewhere.
std::vector<MaterialBox> expected_reach_in_voxels(const VoxelGrid& grid, const std::vector<MaterialBox>& material,
                                                  const std::vector<uint8_t>& domain);

/// That breadth-first search's owners: per cell, the cell of `domain` whose box holds it
/// (itself for a domain cell), or -1 (empty cells, and cells no material face reaches).
std::vector<CellIndex> reach_owners(const VoxelGrid& grid, const std::vector<uint8_t>& domain);

/// Whether a box of this size fits `limit_mm` in some axis-aligned orientation, with
/// `slack_mm` to spare on every axis (room for the float32 rounding of the STL).
bool fits_build_volume(const MaterialBox& box, const std::array<double, 3>& limit_mm, double slack_mm = 1e-3);

}  // namespace interlock
