// choose_grid.h — stage 2: the voxel size and grid placement (paper §4).
//
// In:  the checked mesh (mm) and GridOptions.
// Out: the GridSpec with the fewest undesired (tiny or disconnected) partial voxels among
//      `size_trials` random candidates, and that candidate's VoxelGrid.
//      Resolution mode: h = L / (N - u), u uniform in [0.1, 0.9], so the longest side L gets
//      exactly N voxels; the other axes get ceil(size/h + 0.1). Voxel-size mode keeps h and
//      varies only the placement. Placement: the slack of every axis is split at a random
//      point in [0.2, 0.8], so no grid plane runs through a bounding-box face (at least 2%
//      of a voxel away), which also keeps grid planes off the flat faces that CSG would
//      otherwise meet coplanar (TOOLCHAIN.md 5.2).
// Fails: ErrorCode::InvalidArgument when the grid would have more than max_voxels cells or
//        its lattice more than kMaxLatticePoints points (checked before allocating).
// Seeded: the same mesh, options and seed give the same grid on every platform.
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/grid.h"
#include "interlock/mesh.h"
#include "interlock/result.h"
#include "interlock/sample_voxels.h"

namespace interlock {

constexpr int kDefaultResolution = 12;
constexpr int64_t kMaxLatticePoints = int64_t(1) << 28;  // 256 Mi points, 256 MiB of states
/// --max-voxels default: a grid of more cells is refused before anything is allocated
/// (the part search and the per-voxel data grow with it; 2 M cells is about 126^3).
constexpr int64_t kDefaultMaxVoxels = 2000000;

struct GridOptions {
  int resolution = kDefaultResolution;  ///< voxels along the longest axis (ignored if voxel_size_mm > 0)
  double voxel_size_mm = 0;             ///< fixed voxel size in mm; 0 = derive from resolution
  int subsamples_per_axis = 8;          ///< K of the sample lattice (paper §4)
  int size_trials = 16;                 ///< random candidates tried
  int64_t max_voxels = kDefaultMaxVoxels;  ///< cells of the grid at most (InvalidArgument beyond)
  uint64_t seed = 1;
  SampleOptions sample;
};

struct GridTrial {
  GridSpec spec;
  int64_t tiny = 0, disconnected = 0, full = 0, nonempty = 0;
};

struct GridChoice {
  GridSpec spec;
  VoxelGrid grid;                 ///< the chosen candidate, analysed
  int chosen_trial = 0;
  std::vector<GridTrial> trials;  ///< every candidate, in the order tried
};

Result<GridChoice> choose_grid(const TriMesh& mesh, const GridOptions& options);

}  // namespace interlock
