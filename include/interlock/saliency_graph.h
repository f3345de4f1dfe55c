// saliency_graph.h — saliency of boundary voxels and their connections (paper §4).
//
// Saliency of a boundary voxel: the mean saliency of the mesh vertices inside it (0 when it
// holds none), rescaled so the most salient boundary voxel is 1. Saliency connection
// between two face-neighbouring boundary voxels: the product of their saliencies, strong
// only when both are salient. Seam refinement (paper §5 step 3) keeps parts from being cut
// apart across strong connections.
#pragma once

#include <vector>

#include "interlock/classify_voxels.h"
#include "interlock/grid.h"
#include "interlock/mesh.h"

namespace interlock {

struct SaliencyEdge {
  CellIndex a = 0, b = 0;  ///< a < b, both boundary voxels, face neighbours
  float strength = 0;      ///< saliency(a) * saliency(b), in [0, 1]
};

struct SaliencyGraph {
  std::vector<float> voxel_saliency;  ///< per cell; 0 for non-boundary cells
  std::vector<SaliencyEdge> edges;    ///< ordered by (a, b)
};

/// `vertices` and `saliency` are the mesh the saliency was computed on (the input).
SaliencyGraph build_saliency_graph(const GridSpec& spec, const VoxelClasses& classes,
                                   const std::vector<Vec3>& vertices, const std::vector<float>& saliency);

}  // namespace interlock
