// classify_voxels.h — internal and boundary voxels, and the shape connection graph (paper §4).
//
// Internal: every Full voxel, and every Partial voxel with (i) volume >= internal_min_volume,
//           (ii) no face whose contact area is tiny, i.e. in (0, tiny_contact], and (iii) at
//           least one Full face neighbour.
//           Also every bridge: a Partial voxel (iv) at least bridge_min_volume full, with no
//           tiny contact face, whose strong faces touch internal voxels of two regions that
//           are not otherwise face-connected (a wall running diagonally through the grid: its
//           internal voxels step corner to corner, and without bridges each stretch would be
//           its own region, too small for the parts).
// Boundary: every other non-empty voxel.
// Shape connection graph: one edge per boundary voxel and non-empty face neighbour, with the
//           contact area of the shared face; strength none / weak / normal / strong for
//           contact 0, (0, 0.05], (0.05, 0.25], (0.25, 1].
#pragma once

#include <cstdint>
#include <vector>

#include "interlock/grid.h"

namespace interlock {

struct ClassifyOptions {
  /// (i): the paper gives no number. 0.6 reproduces its Table 2 best on the one model whose
  /// grid we match exactly (Bunny 12x12x9: 536 voxels and 116 full, as in the paper; 0.6
  /// gives 228 internal before deformation against the paper's 224, 0.5 gives 241, 0.7 211).
  /// Below about half a voxel the blocking would rest on a thin shell once CSG trims it.
  double internal_min_volume = 0.6;
  /// (ii): the paper's "weak" connection bound; a face this thin cannot carry blocking force.
  double tiny_contact = 0.05;
  /// (iv): half a voxel: a bridge carries the blocking between two regions, so it must be
  /// solid enough to be a link of the part, but it sits where the wall steps diagonally and
  /// is rarely as full as (i) asks.
  double bridge_min_volume = 0.5;
};

enum class CellRole : uint8_t { Outside = 0, Internal = 1, Boundary = 2 };
enum class Connection : uint8_t { None = 0, Weak = 1, Normal = 2, Strong = 3 };

Connection connection_of(float contact);
const char* connection_name(Connection c);

/// The contact fraction of the face between cell c and its neighbour q across direction d
/// (the smaller of the two voxels' estimates).
float face_contact(const VoxelGrid& grid, CellIndex c, int d, CellIndex q);

struct ShapeEdge {
  CellIndex a = 0, b = 0;  ///< a is a boundary voxel; b its neighbour across face `dir`
  int dir = 0;
  float contact = 0;
  Connection strength = Connection::None;
};

struct VoxelClasses {
  std::vector<CellRole> roles;  ///< per cell
  int64_t full = 0, internal = 0, boundary = 0;
  int64_t bridges = 0;  ///< boundary-class voxels made internal to join regions (counted in internal)
  std::vector<ShapeEdge> shape_graph;  ///< each unordered pair once, ordered by (a, dir)
};

VoxelClasses classify_voxels(const VoxelGrid& grid, const ClassifyOptions& options);

}  // namespace interlock
