// attach_boundary.h — stage 7: attach the boundary voxels to the initial parts (the
// paper's Algorithm 1, section 5 step 2; the blocking check of ALGORITHM.md §4.2).
//
// In:  the verified layout of the internal parts, the voxel grid (face contacts) and the
//      classes. Every non-empty cell without a part is to be attached (boundary voxels and
//      internal voxels outside the extraction's connected volume).
// Method (Algorithm 1): passes over the unattached voxels in cell order; for each, every
//      face-neighbouring part P_k is skipped when the strongest face contact between the
//      voxel and P_k is none or weak (the shape connection graph), when P_k's voxel box
//      would no longer fit the build volume, or when the voxel would block a part from
//      P_1 to P_k: it lies in the sweep of an earlier part P_j (j < k; P_k is still in place
//      when P_j leaves), or a later part lies ahead of it along P_k's direction (P_k could
//      not leave). Among the rest, the part with the largest contact area wins. A pass that
//      attaches nothing ends the stage.
// Out: the layout with the attached voxels labelled; the report lists what stayed
//      unattached (the caller regenerates the parts with another seed).
// Never breaks: parts stay face-connected, removable in order, within the build volume;
//      blocking counts solid contacts only, so it cannot weaken.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "interlock/classify_voxels.h"
#include "interlock/grid.h"
#include "interlock/material_boxes.h"
#include "interlock/parts.h"

namespace interlock {

struct VerifyOptions;

struct AttachOptions {
  std::array<int, 3> build_volume{0, 0, 0};  ///< per part, in voxels, any axis order; 0 = none
  /// With both set, a part fits when its material does (material_boxes.h), not its voxels.
  std::array<double, 3> build_volume_mm{0, 0, 0};
  const std::vector<MaterialBox>* material = nullptr;  ///< per cell
  /// Before Algorithm 1, grow each part into the voxels of its own exit sweep (which no
  /// later part may take), with the same checks (ALGORITHM.md §4.3).
  bool forced_pass = true;
  /// After Algorithm 1 stalls, attach what is left over weak connections too (counted in
  /// AttachReport::weak; the pipeline prefers a set of parts that needs none).
  bool weak_fallback = true;
  /// When set (per cell, reach_owners): before Algorithm 1, each voxel joins the part of
  /// the domain cell it was counted with when the extraction sized the parts
  /// (ExtractOptions::reach), with the same checks, in passes until none attaches; the
  /// parts then stay within the boxes the extraction planned. Algorithm 1 takes the rest.
  const std::vector<CellIndex>* owner = nullptr;
};

/// Why a candidate part was passed over (counted over the whole stage).
struct AttachRejections {
  int64_t weak_connection = 0, build_volume = 0, blocks_earlier = 0, blocked_ahead = 0;
};

struct AttachReport {
  int passes = 0;
  int64_t attached = 0;  ///< all attached voxels, the forced ones included
  int64_t forced = 0;    ///< attached by the forced pass
  int64_t by_owner = 0;  ///< attached to the part planned for them (AttachOptions::owner)
  int64_t weak = 0;      ///< attached over a weak connection (the fallback)
  int64_t room_made = 0; ///< placed after a neighbouring part made room (make_room_for_unattached)
  int64_t unblocked = 0; ///< net placed by moving the voxels in their way (move_blockers_for_unattached)
  std::vector<CellIndex> unattached;  ///< empty on success
  AttachRejections rejected;
  bool ok() const { return unattached.empty(); }
};

AttachReport attach_boundary_voxels(PartLayout& layout, const VoxelGrid& grid, const VoxelClasses& classes,
                                    const AttachOptions& options);

/// Boundary voxels the attachment left (`left`, label 0): each joins a neighbouring part
/// that then hands its cells outside its best fitting window to its own neighbours
/// (gather_base, at most `max_cells` of them), kept only when the exact verifier passes
/// with the build volume on the material (`material` per cell, mm). Returns the voxels
/// placed; `left` keeps the others. Nothing changes without a build volume. `accept`, when
/// set, must also pass for a repair to stay (the caller's own checks, e.g. whole material).
int64_t make_room_for_unattached(PartLayout& layout, std::vector<CellIndex>& left, const std::vector<MaterialBox>& material,
                                 const std::array<double, 3>& build_volume_mm, int group_size, int64_t max_cells,
                                 const std::function<bool(const PartLayout&)>& accept = {});


/// Voxels the attachment left (`left`, label 0) because other voxels stand in their way:
/// for each neighbouring part k (over a normal or strong face), the voxels of later parts
/// ahead of the voxel along k's direction, of earlier parts behind it along theirs, and,
/// with `verify`'s build volume and material, k's cells outside the best fitting window
/// that holds the voxel. At most `max_moved` of them, internal or not, are taken off their
/// parts (with what hung on them only), the voxel joins k, and the attachment (`attach`)
/// places them again. Kept only when fewer voxels are left, none of them internal, and the
/// exact verifier (`verify`) and `accept` pass. Where no such move is left, up to
/// `sideways` times a move that leaves as many, but other voxels than at any step before
/// (what it moved may be what blocked another), then such moves again; kept only when they
/// end with fewer left than before it. Returns how many fewer are left; `left` is what
/// remains. When none fewer are, the layout and `left` are as they were.
int64_t move_blockers_for_unattached(PartLayout& layout, const VoxelGrid& grid, const VoxelClasses& classes,
                                     const AttachOptions& attach, const VerifyOptions& verify, int max_moved,
                                     int sideways, std::vector<CellIndex>& left,
                                     const std::function<bool(const PartLayout&)>& accept = {});

}  // namespace interlock
