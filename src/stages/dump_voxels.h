// dump_voxels.h — files a person can open (MeshLab, Blender, a slicer) to see a stage.
#pragma once

#include <string>

#include "interlock/classify_voxels.h"
#include "interlock/grid.h"
#include "interlock/mesh.h"
#include "interlock/parts.h"
#include "interlock/result.h"

namespace interlock {

/// One cube per non-empty voxel (shrunk to 90% so neighbours stay apart), coloured:
/// full green, internal partial light green, boundary orange, tiny blue, disconnected red.
/// Without `classes`, partial voxels are orange. ASCII PLY with vertex colours.
Status dump_voxels(const std::string& path, const VoxelGrid& grid, const VoxelClasses* classes);

/// One cube per part voxel, one colour per part.
Status dump_parts(const std::string& path, const GridSpec& spec, const PartLayout& layout);

/// The mesh with per-vertex saliency as colour (blue low, through green and yellow, to red
/// high, scaled to the largest value) and as a float property "saliency".
Status dump_saliency(const std::string& path, const TriMesh& mesh, const std::vector<float>& saliency);

/// The mesh as ASCII PLY.
Status dump_mesh(const std::string& path, const TriMesh& mesh);

}  // namespace interlock
