// part_count.cpp — the automatic part count's schedule: its lower bounds (the boxes'
// volumes, cells no part can hold two of), the counts it climbs through, the thin-wall
// grid, and the closest attempt it reports.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "interlock/format_mm.h"
#include "interlock/part_count_bound.h"
#include "interlock/pipeline.h"

namespace interlock {

const PipelineResult::CountTried* closest_attempt(const std::vector<PipelineResult::CountTried>& tried) {
  const PipelineResult::CountTried* best = nullptr;
  for (const auto& t : tried)
    if (t.unattached >= 0 && (!best || t.unattached < best->unattached)) best = &t;
  return best;
}

std::string closest_attempt_note(const std::vector<PipelineResult::CountTried>& tried) {
  const PipelineResult::CountTried* best = closest_attempt(tried);
  if (!best) return "";
  const std::string n = std::to_string(best->parts), res = std::to_string(best->resolution);
  return "the closest: " + n + " parts at resolution " + res + " left " + std::to_string(best->unattached) +
         (best->unattached == 1 ? " voxel" : " voxels") + " unattached (--parts " + n + " --resolution " + res +
         " with a longer --time-limit may split it)";
}

namespace {

/// The model's box sides and the build volume's, each sorted: a part is turned so that its
/// longest side lies along the volume's longest (fits_build_volume).
std::array<std::array<double, 3>, 2> sorted_sides(const Vec3& size, const std::array<double, 3>& volume) {
  std::array<double, 3> e{size.x, size.y, size.z}, w = volume;
  std::sort(e.begin(), e.end());
  std::sort(w.begin(), w.end());
  return {e, w};
}

}  // namespace

std::string size_over_volume_note(const Vec3& size, const std::array<double, 3>& volume) {
  const auto [e, w] = sorted_sides(size, volume);
  size_t worst = 0;
  for (size_t a = 1; a < 3; ++a)
    if (e[a] * w[worst] > e[worst] * w[a]) worst = a;
  if (!(e[worst] > 0 && w[worst] > 0)) return "";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.1f", e[worst] / w[worst]);
  return std::string("the model's sides are up to ") + ratio + " times the build volume's (" +
         format_mm(std::round(e[worst] * 10) / 10) + " mm against " + format_mm(std::round(w[worst] * 10) / 10) + " mm)";
}

int thin_wall_resolution(double longest_mm, double volume_mm3, double area_mm2) {
  if (!(longest_mm > 0 && volume_mm3 > 0 && area_mm2 > 0)) return 0;
  return int(std::ceil(longest_mm / (volume_mm3 / area_mm2) - 1e-9));
}

int next_auto_count(int n, int cap) {
  // From 4, to the cap of 45: 4, 6, 9, 14, 21, 32, 45. Steps of one (4, 5, 6, ...) spent a
  // grid's time on counts a third of what a tight volume needs: a failing count costs its
  // whole share.
  return std::min(std::max(n + 1, (3 * n + 1) / 2), std::max(cap, n));
}

int first_count_from(int first, int bound, int cap) {
  int n = first;
  while (n < bound) {
    const int next = next_auto_count(n, std::max(cap, bound));
    if (next <= n) break;
    n = next;
  }
  return n;
}

int smallest_part_count(const PipelineResult& r, const PipelineOptions& options) {
  // A lower bound: the parts' boxes must cover the model's, so at least the ratio of the
  // volumes of the two boxes (sorted sides against sorted limits), and 2.
  if (options.build_volume_mm[0] <= 0) return options.extraction.parts;  // no limit: the default count
  const auto [e, w] = sorted_sides(r.input.bbox_mm.size(), options.build_volume_mm);
  double ratio = 1;
  for (int a = 0; a < 3; ++a) ratio *= std::max(1.0, e[size_t(a)] / w[size_t(a)]);
  return std::clamp(int(std::ceil(ratio - 1e-9)), 2, options.max_auto_parts);
}

Status bound_part_count(PipelineResult& r, const PipelineOptions& options) {
  // A 200 mm bar into 110 mm cubes spent 20 of its 28 s on 2 and 3 parts, which its four
  // corners rule out.
  r.cells_apart = 0;
  if (!(options.build_volume_mm[0] > 0) || !build_volume_in_voxels(options.build_volume_mm, r.grid.voxel_size, 0))
    return Ok{};
  const int at_most = std::max(options.max_auto_parts, options.extraction.parts);
  r.cells_apart = int(cells_pairwise_apart(r.grid.dims, r.material, options.build_volume_mm, at_most).size());
  const std::string why =
      std::to_string(r.cells_apart) + " voxels of the model lie pairwise too far apart for one part to hold two of them";
  if (!options.auto_parts && r.cells_apart > options.extraction.parts)
    return make_error(ErrorCode::NoSolution, std::to_string(options.extraction.parts) +
                                                 " parts cannot fit the build volume: " + why + "; use --parts " +
                                                 std::to_string(r.cells_apart) + " or more, or a larger build volume");
  if (options.auto_parts && r.cells_apart > options.max_auto_parts)
    return make_error(ErrorCode::NoSolution, "the build volume needs more than " + std::to_string(options.max_auto_parts) +
                                                 " parts, the automatic count's most: " + why +
                                                 "; give --parts, or a larger build volume");
  return Ok{};
}

}  // namespace interlock
