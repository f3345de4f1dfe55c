// refine_seams.cpp — greedy single-voxel moves across salient seams, each verified.
#include "interlock/refine_seams.h"

#include <algorithm>
#include <numeric>

namespace interlock {

int material_pieces(const PartLayout& layout, const VoxelGrid& grid, PartId k) {
  std::vector<uint8_t> seen(layout.labels.size(), 0);
  std::vector<CellIndex> stack;
  int pieces = 0;
  for (CellIndex start = 0; start < CellIndex(layout.labels.size()); ++start) {
    if (layout.labels[size_t(start)] != k || seen[size_t(start)]) continue;
    ++pieces;
    seen[size_t(start)] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const CellIndex c = stack.back();
      stack.pop_back();
      for (int d = 0; d < 6; ++d) {
        const CellIndex q = layout.neighbour(c, d);
        if (q < 0 || seen[size_t(q)] || layout.labels[size_t(q)] != k || !(face_contact(grid, c, d, q) > 0)) continue;
        seen[size_t(q)] = 1;
        stack.push_back(q);
      }
    }
  }
  return pieces;
}

double seam_score(const PartLayout& layout, const SaliencyGraph& saliency) {
  double s = 0;
  for (const SaliencyEdge& e : saliency.edges) {
    const PartId a = layout.labels[size_t(e.a)], b = layout.labels[size_t(e.b)];
    if (a > 0 && b > 0 && a != b) s += double(e.strength);
  }
  return s;
}

SeamReport refine_seams(PartLayout& layout, const VoxelGrid& grid, const SaliencyGraph& saliency,
                        const VerifyOptions& verify, const SeamOptions& options) {
  SeamReport report;
  report.score_before = report.score_after = seam_score(layout, saliency);
  if (!options.enabled) return report;
  // The saliency edges at each cell, for the score change of a move.
  std::vector<std::vector<uint32_t>> at(layout.labels.size());
  for (size_t i = 0; i < saliency.edges.size(); ++i) {
    at[size_t(saliency.edges[i].a)].push_back(uint32_t(i));
    at[size_t(saliency.edges[i].b)].push_back(uint32_t(i));
  }
  auto delta = [&](CellIndex v, PartId to) {  // score change if v joins `to`
    double d = 0;
    const PartId from = layout.labels[size_t(v)];
    for (uint32_t i : at[size_t(v)]) {
      const SaliencyEdge& e = saliency.edges[i];
      const PartId other = layout.labels[size_t(e.a == v ? e.b : e.a)];
      if (other == 0) continue;
      d += double(e.strength) * (double(other != to) - double(other != from));
    }
    return d;
  };
  auto well_joined = [&](CellIndex v, PartId to) {  // a normal or strong face with `to`
    for (int d = 0; d < 6; ++d) {
      const CellIndex q = layout.neighbour(v, d);
      if (q < 0 || layout.labels[size_t(q)] != to) continue;
      if (connection_of(face_contact(grid, v, d, q)) >= Connection::Normal) return true;
    }
    return false;
  };
  std::vector<size_t> order(saliency.edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return saliency.edges[x].strength > saliency.edges[y].strength; });
  for (bool improved = true; improved && report.trials < options.max_trials;) {
    improved = false;
    for (size_t i : order) {
      if (report.trials >= options.max_trials) break;
      const SaliencyEdge& e = saliency.edges[i];
      const PartId pa = layout.labels[size_t(e.a)], pb = layout.labels[size_t(e.b)];
      if (pa == 0 || pb == 0 || pa == pb) continue;
      // Either voxel may cross; the better score change first.
      struct Try {
        CellIndex v;
        PartId to;
        double d;
      } tries[2] = {{e.a, pb, delta(e.a, pb)}, {e.b, pa, delta(e.b, pa)}};
      if (tries[1].d < tries[0].d) std::swap(tries[0], tries[1]);
      for (const Try& t : tries) {
        if (!(t.d < -1e-12) || !well_joined(t.v, t.to)) continue;
        const PartId from = layout.labels[size_t(t.v)];
        layout.labels[size_t(t.v)] = t.to;
        ++report.trials;
        if (material_pieces(layout, grid, from) == 1 && material_pieces(layout, grid, t.to) == 1 &&
            verify_interlocking(layout, verify).ok) {
          ++report.moves;
          improved = true;
          break;
        }
        layout.labels[size_t(t.v)] = from;
      }
    }
  }
  report.score_after = seam_score(layout, saliency);
  return report;
}

}  // namespace interlock
