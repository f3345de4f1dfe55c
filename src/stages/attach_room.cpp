// attach_room.cpp — a boundary voxel no part can take for the build volume: a neighbouring
// part makes room by handing its cells outside its best fitting window to its own
// neighbours (gather_base), every step checked by the exact verifier.
#include <algorithm>

#include "interlock/attach_boundary.h"
#include "interlock/verify_interlocking.h"
#include "stages/gather_base.h"

namespace interlock {

int64_t make_room_for_unattached(PartLayout& layout, std::vector<CellIndex>& left, const std::vector<MaterialBox>& material,
                                 const std::array<double, 3>& build_volume_mm, int group_size, int64_t max_cells,
                                 const std::function<bool(const PartLayout&)>& accept) {
  if (material.size() != layout.labels.size() || !(build_volume_mm[0] > 0)) return 0;
  detail::GatherLimits limits;
  limits.limit = build_volume_mm;
  limits.slack = 1e-3;  // as the verifier's fits_build_volume
  limits.group_size = group_size;
  limits.max_cells = max_cells;
  VerifyOptions verify;
  verify.group_size = group_size;
  verify.build_volume_mm = build_volume_mm;
  verify.material = &material;
  int64_t placed = 0;
  std::vector<CellIndex> still;
  for (const CellIndex v : left) {
    if (layout.labels[size_t(v)] != 0) continue;  // placed by an earlier repair's moves
    bool done = false;
    for (int e = 0; e < 6 && !done; ++e) {
      const CellIndex q = layout.neighbour(v, e);
      const PartId to = q >= 0 ? layout.labels[size_t(q)] : PartId(0);
      if (to == 0) continue;
      // The voxel joins `to`, which then sheds what lies outside its best window.
      const std::vector<PartId> before = layout.labels;
      layout.labels[size_t(v)] = to;
      if (detail::gather_base(layout, to, material, limits, v) && verify_interlocking(layout, verify).ok &&
          (!accept || accept(layout))) {
        done = true;
      } else {
        layout.labels = before;
      }
    }
    if (done) ++placed;
    else still.push_back(v);
  }
  left = std::move(still);
  return placed;
}

}  // namespace interlock
