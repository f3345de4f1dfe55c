// verify_interlocking.h — the exact interlocking verifier (ALGORITHM.md §3), independent of
// the extractor: it shares only the PartLayout type with it.
//
// Checks, each with a witness on failure:
//   labels       every label in [0, n], every part non-empty
//   connected    every part face-connected (all its cells)
//   build_volume every part's voxel box (or material box) fits the build volume, any axis permutation
//   disassembly  part k leaves along its stated direction in one straight move once parts
//                1..k-1 are gone: no cell of a later part lies ahead of any of its cells
//                (sweeps over all cells, since CSG only removes material)
//   interlocking the full assembly interlocks with part 1 as the only key: for each axis the
//                directional blocking graph is strongly connected or has exactly the two
//                SCCs {1} and the rest, at least one axis the latter (ALGORITHM.md §1.3).
//                Blocking counts only contacts between two solid (internal) cells.
//   recursive    group size 3: every intermediate assembly {k..n}, k <= n-2, interlocks
//                with part k as its key
// Cost: O(cells + n^3).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interlock/material_boxes.h"
#include "interlock/parts.h"

namespace interlock {

struct VerifyOptions {
  int group_size = 3;                          ///< 3: recursive interlocking; > 3: general
  std::array<int, 3> build_volume{0, 0, 0};    ///< in voxels; all 0 = no limit
  /// With both set, the build-volume check is on the parts' material instead of their
  /// voxel boxes: the union of their cells' boxes (material_boxes.h) must fit this size.
  std::array<double, 3> build_volume_mm{0, 0, 0};
  const std::vector<MaterialBox>* material = nullptr;  ///< per cell
};

struct VerifyFailure {
  std::string check;          ///< which check (names above)
  std::string message;        ///< one line for a person
  std::vector<int> parts;     ///< the parts involved (e.g. the subset that can move)
  int direction = -1;         ///< 0..5 when a direction is involved
  std::vector<CellIndex> cells;  ///< witness cells, when useful
};

struct VerifyReport {
  bool ok = false;
  std::vector<VerifyFailure> failures;
  /// For every part k (index k-1), the directions it can leave along at its turn (bit d).
  std::vector<uint8_t> removable_directions;
};

VerifyReport verify_interlocking(const PartLayout& layout, const VerifyOptions& options);

// --- the pieces, exposed for tests and for the extractor's acceptance checks -----------

/// Directional blocking graph for +x, +y, +z: edge a -> b (parts 1..n, as bits in
/// adjacency[axis][a-1][b-1]) when a solid cell of a has a solid cell of b at +axis.
/// G(-axis) is the transpose.
struct BlockingGraphs {
  int n = 0;
  std::array<std::vector<std::vector<uint8_t>>, 3> adjacency;
};
BlockingGraphs blocking_graphs(const PartLayout& layout);

/// The DBG criterion on the sub-assembly `members` (part numbers) with `key`: 1 when it
/// interlocks with that key, 0 when not; on failure `moving` gets a freely moving subset
/// other than {key} and its complement, and `direction` the direction it moves in.
bool is_interlocking(const BlockingGraphs& g, const std::vector<int>& members, int key, std::vector<int>* moving,
                     int* direction);

}  // namespace interlock
