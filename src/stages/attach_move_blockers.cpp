// attach_move_blockers.cpp — a voxel the attachment left because other voxels stand in its
// way: those are taken off their parts, the voxel joins the part they kept it from, and the
// attachment places them again; kept only when fewer voxels are left (or, once in a
// while, others that the next move may place) and the exact verifier passes.
#include <algorithm>

#include "interlock/attach_boundary.h"
#include "interlock/verify_interlocking.h"
#include "stages/gather_base.h"

namespace interlock {
namespace {

/// The voxels that keep `v` out of part k by the sweeps, added to `out`: those of later
/// parts ahead of it along k's direction, and those of earlier parts behind it along
/// theirs (v in their sweep).
void sweep_blockers(const PartLayout& layout, CellIndex v, PartId k, std::vector<CellIndex>& out) {
  const int dk = layout.directions[size_t(k - 1)];
  if (dk >= 0)
    for (CellIndex c = layout.neighbour(v, dk); c >= 0; c = layout.neighbour(c, dk))
      if (layout.labels[size_t(c)] > k) out.push_back(c);
  for (PartId j = 1; j < k; ++j) {
    const int dj = layout.directions[size_t(j - 1)];
    for (CellIndex c = layout.neighbour(v, dj ^ 1); c >= 0; c = layout.neighbour(c, dj ^ 1))
      if (layout.labels[size_t(c)] == j) out.push_back(c);
  }
}

/// The cells of part k outside the fitting window with the most of k's cells that holds `v`
/// too, added to `out`: with them gone, k and v fit the build volume. False when no window
/// holds v.
bool outside_window(const PartLayout& layout, CellIndex v, PartId k, const std::vector<MaterialBox>& material,
                    const std::array<double, 3>& limit, std::vector<CellIndex>& out) {
  MaterialBox box = material[size_t(v)];
  std::vector<uint8_t> mask(layout.labels.size(), 0);
  for (size_t c = 0; c < layout.labels.size(); ++c)
    if (layout.labels[c] == k) {
      box.add(material[c]);
      mask[c] = 1;
    }
  if (fits_build_volume(box, limit)) return true;
  mask[size_t(v)] = 1;
  detail::CellWindow w;
  if (!detail::best_fitting_window(layout.dims, mask, material, limit, 1e-3, v, w)) return false;
  for (CellIndex c = 0; c < CellIndex(mask.size()); ++c)
    if (layout.labels[size_t(c)] == k && !w.contains(layout.dims, c)) out.push_back(c);
  return true;
}

/// Voxels of part p no longer joined to its internal voxels over normal or strong faces
/// (their link was taken off): unlabelled, to be attached again.
void drop_cut_off(PartLayout& layout, const VoxelGrid& grid, PartId p) {
  std::vector<uint8_t> reached(layout.labels.size(), 0);
  std::vector<CellIndex> queue;
  for (CellIndex c = 0; c < CellIndex(layout.labels.size()); ++c)
    if (layout.labels[size_t(c)] == p && layout.solid[size_t(c)]) {
      reached[size_t(c)] = 1;
      queue.push_back(c);
    }
  for (size_t h = 0; h < queue.size(); ++h)
    for (int d = 0; d < 6; ++d) {
      const CellIndex q = layout.neighbour(queue[h], d);
      if (q < 0 || reached[size_t(q)] || layout.labels[size_t(q)] != p) continue;
      if (connection_of(face_contact(grid, queue[h], d, q)) < Connection::Normal) continue;
      reached[size_t(q)] = 1;
      queue.push_back(q);
    }
  for (size_t c = 0; c < layout.labels.size(); ++c)
    if (layout.labels[c] == p && !reached[c]) layout.labels[c] = 0;
}

std::vector<CellIndex> sorted(std::vector<CellIndex> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

int64_t unlabelled(const PartLayout& layout, const VoxelClasses& classes) {
  int64_t n = 0;
  for (size_t c = 0; c < layout.labels.size(); ++c) n += layout.labels[c] == 0 && classes.roles[c] != CellRole::Outside;
  return n;
}

/// One move: the first leftover and neighbouring part whose blockers, moved, leave fewer
/// voxels (or, `sideways`, as many but a list not in `seen`) and pass the checks. False
/// when no such move is left; the layout is then as it was.
bool one_move(PartLayout& layout, const VoxelGrid& grid, const VoxelClasses& classes, const AttachOptions& attach,
              const VerifyOptions& verify, int max_moved, bool sideways, std::vector<std::vector<CellIndex>>& seen,
              std::vector<CellIndex>& left, const std::function<bool(const PartLayout&)>& accept) {
  const bool by_volume = verify.material && verify.material->size() == layout.labels.size() && verify.build_volume_mm[0] > 0;
  std::vector<CellIndex> moved;
  std::vector<PartId> touched;
  // Every refused try puts the labels back, so what a try starts from is this.
  const std::vector<PartId> saved = layout.labels;
  const int64_t left_before = unlabelled(layout, classes);
  for (const CellIndex v : left) {
    if (layout.labels[size_t(v)] != 0) continue;
    for (int e = 0; e < 6; ++e) {
      const CellIndex q = layout.neighbour(v, e);
      const PartId k = q >= 0 ? layout.labels[size_t(q)] : PartId(0);
      if (k == 0 || connection_of(face_contact(grid, v, e, q)) < Connection::Normal) continue;
      moved.clear();
      sweep_blockers(layout, v, k, moved);
      if (by_volume && !outside_window(layout, v, k, *verify.material, verify.build_volume_mm, moved)) continue;
      std::sort(moved.begin(), moved.end());
      moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
      if (moved.empty() || int(moved.size()) > max_moved) continue;  // nothing to move: not what left v
      touched.clear();
      for (CellIndex c : moved) {
        touched.push_back(layout.labels[size_t(c)]);
        layout.labels[size_t(c)] = 0;
      }
      layout.labels[size_t(v)] = k;
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (PartId p : touched) drop_cut_off(layout, grid, p);
      AttachReport again = attach_boundary_voxels(layout, grid, classes, attach);
      const bool internal_left =
          std::any_of(moved.begin(), moved.end(), [&](CellIndex c) { return layout.solid[size_t(c)] && layout.labels[size_t(c)] == 0; });
      const int64_t now = int64_t(again.unattached.size());
      std::vector<CellIndex> now_left;
      if (sideways && now == left_before) now_left = sorted(again.unattached);
      const bool wanted = sideways ? now == left_before && std::find(seen.begin(), seen.end(), now_left) == seen.end()
                                   : now < left_before;
      if (!internal_left && wanted && verify_interlocking(layout, verify).ok && (!accept || accept(layout))) {
        seen.push_back(sideways ? std::move(now_left) : sorted(again.unattached));
        left = std::move(again.unattached);
        return true;  // `left` is another list now: the loop over it ends here
      }
      layout.labels = saved;
    }
  }
  return false;
}

}  // namespace

int64_t move_blockers_for_unattached(PartLayout& layout, const VoxelGrid& grid, const VoxelClasses& classes,
                                     const AttachOptions& attach, const VerifyOptions& verify, int max_moved, int sideways,
                                     std::vector<CellIndex>& left, const std::function<bool(const PartLayout&)>& accept) {
  const int64_t before = int64_t(left.size());
  std::vector<std::vector<CellIndex>> seen{sorted(left)};  // the leftover lists met, never met again
  auto fewer_moves = [&] {
    while (one_move(layout, grid, classes, attach, verify, max_moved, false, seen, left, accept)) {
    }
  };
  fewer_moves();
  // Stuck: a sideways move, then moves that leave fewer again, kept only when they end
  // below where it was stuck (else back to that, and the next sideways move, if any, is
  // another: its list is in `seen`). Sideways moves taken whenever one came up, before the
  // plain moves were stuck, left more on 7 of the unit test's cube seeds 1-60 (fewer on 11).
  for (int s = 0; s < sideways && !left.empty(); ++s) {
    const std::vector<PartId> stuck_labels = layout.labels;
    const std::vector<CellIndex> stuck_left = left;
    if (!one_move(layout, grid, classes, attach, verify, max_moved, true, seen, left, accept)) break;
    fewer_moves();
    if (left.size() < stuck_left.size()) continue;
    layout.labels = stuck_labels;
    left = stuck_left;
  }
  return before - int64_t(left.size());
}

}  // namespace interlock
