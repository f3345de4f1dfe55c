// assembly_file.h — the output folder's assembly.json (format "interlock-assembly",
// version 1): what `interlock verify DIR` reads.
//
//   {"format": "interlock-assembly", "version": 1,
//    "build_volume_mm": [x, y, z] (0s: none),
//    "grid": {"origin_mm": [...], "voxel_size_mm": h, "dims": [nx, ny, nz]},
//    "labels": [nx*ny*nz ints, x fastest, then y, then z; 0 = no part, k = rank k],
//    "solid": [nx*ny*nz 0/1, 1 = internal cell],
//    "parts": [{"rank": k, "file": "part_01.stl", "removal_direction": "+x".."-z" | null}],
//    "group_size": K, ...}
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interlock/parts.h"
#include "interlock/result.h"

namespace interlock {

struct AssemblyFile {
  PartLayout layout;
  int group_size = 3;
  double voxel_size_mm = 0;
  std::array<double, 3> build_volume_mm{0, 0, 0};
  std::vector<std::string> part_files;  ///< per rank, relative to the folder
  /// "whole_model": the model fit the build volume as it was, one part, no grid (then
  /// "grid" is null, "labels" and "solid" empty, and the layout has no cells).
  bool whole = false;
};

/// Reads DIR/assembly.json. InvalidInput naming the file and the defect when it is
/// missing, not JSON, another format or version, or inconsistent (sizes, ranks, labels,
/// directions).
Result<AssemblyFile> read_assembly(const std::string& dir);

/// The core of assembly.json for `a` (the fields above); the pipeline adds its own.
std::string assembly_json(const AssemblyFile& a, const std::array<double, 3>& origin_mm);

/// "+x" -> 0 ... "-z" -> 5; -1 when not a direction.
int parse_direction(const std::string& name);

}  // namespace interlock
