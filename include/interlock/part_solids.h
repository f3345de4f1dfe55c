// part_solids.h — stage 10: clearance, and each part's voxels as one closed solid that the
// CSG stage intersects with the model (paper section 5, step 4).
//
// Every voxel is cut along each axis at 0, g, h/2 and h - g (g = clearance / 2), which
// makes a rectilinear grid of sub-cells. A sub-cell of a part's own voxel stays in the
// part unless it lies within g of a face, edge or corner shared with another part's voxel:
// that is the clearance, half from each side of a mating face, so two mating faces end up
// exactly `clearance` apart; faces towards empty space keep their full size. A sub-cell of
// an empty voxel (or of the ring of voxels around the grid) joins the part when the only
// part among the voxels it touches is this one: outer faces reach up to half a voxel past
// the cells, so the cut keeps the whole model surface, and solids of different parts never
// overlap or touch. The union is meshed with detail/box_union_mesh (diagonal contacts split
// and moved apart by split_offset).
// Fails: InvalidArgument when the clearance is negative or not below half a voxel.
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/grid.h"
#include "interlock/mesh.h"
#include "interlock/parts.h"
#include "interlock/result.h"

namespace interlock {

constexpr double kDefaultClearanceMm = 0.2;  ///< the middle of the FDM sliding-fit range
/// Clearances above this fraction of the voxel size get a warning (parts lose much volume).
constexpr double kClearanceWarnFraction = 0.1;

struct SolidOptions {
  double clearance_mm = kDefaultClearanceMm;  ///< total gap between two mating faces
  double split_offset = 1e-3;                 ///< fraction of the voxel size
};

struct PartSolid {
  TriMesh mesh;                  ///< closed, 2-manifold, outward
  int64_t nonmanifold_edges = 0;  ///< diagonal contacts split (TOOLCHAIN.md 5.3)
  int64_t split_vertices = 0;
};

/// One solid per part, index k-1 for part k.
Result<std::vector<PartSolid>> build_part_solids(const GridSpec& grid, const PartLayout& layout,
                                                 const SolidOptions& options);

}  // namespace interlock
