// refine_seams.h — stage 8: move cutting seams off salient regions (paper section 5,
// step 3; ALGORITHM.md §4.4).
//
// Seam score: the sum of saliency products (the saliency connection graph) over pairs of
// neighbouring boundary voxels that lie in different parts. For each such pair, strongest
// first, the two voxels are tried in one part: either one moves to the other's part. A move
// is kept when it lowers the score, the voxel touches its new part over a normal or strong
// face (no fragile bridges), both parts stay one piece over faces that carry material
// (material_pieces), and the whole layout still passes the verifier (parts
// connected, removable in order, interlocking, within the build volume). Sweeps repeat
// while they improve, within a trial budget. The score never rises.
#pragma once

#include <cstdint>

#include "interlock/classify_voxels.h"
#include "interlock/grid.h"
#include "interlock/parts.h"
#include "interlock/saliency_graph.h"
#include "interlock/verify_interlocking.h"

namespace interlock {

struct SeamOptions {
  bool enabled = true;
  int64_t max_trials = 20000;  ///< verifier calls
};

struct SeamReport {
  double score_before = 0, score_after = 0;
  int moves = 0;
  int64_t trials = 0;
};

/// Pieces of part k when only faces that carry material (contact > 0) join its voxels: 1
/// for a part that stays one solid after CSG (voxel faces alone may join voxels whose
/// model pieces never meet). 0 for an empty part.
int material_pieces(const PartLayout& layout, const VoxelGrid& grid, PartId k);

/// The seam score of a layout.
double seam_score(const PartLayout& layout, const SaliencyGraph& saliency);

SeamReport refine_seams(PartLayout& layout, const VoxelGrid& grid, const SaliencyGraph& saliency,
                        const VerifyOptions& verify, const SeamOptions& options);

}  // namespace interlock
