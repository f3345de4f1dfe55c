#include "detail/weld_vertices.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace interlock::detail {

WeldStats weld_vertices(TriMesh& mesh, bool by_position) {
  WeldStats stats;
  const size_t nv = mesh.vertices.size();
  std::vector<int32_t> representative(nv);
  std::iota(representative.begin(), representative.end(), 0);
  if (by_position) {
    std::vector<int32_t> order(nv);
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](int32_t i) {
      const Vec3& p = mesh.vertices[static_cast<size_t>(i)];
      return std::make_tuple(p.x, p.y, p.z);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int32_t a, int32_t b) { return key(a) < key(b); });
    for (size_t i = 1; i < nv; ++i) {
      const int32_t prev = order[i - 1], cur = order[i];
      if (mesh.vertices[static_cast<size_t>(prev)] == mesh.vertices[static_cast<size_t>(cur)]) {
        representative[static_cast<size_t>(cur)] = representative[static_cast<size_t>(prev)];
        ++stats.merged;
      }
    }
  }
  std::vector<bool> used(nv, false);
  for (auto& t : mesh.triangles)
    for (auto& v : t) {
      v = representative[static_cast<size_t>(v)];
      used[static_cast<size_t>(v)] = true;
    }
  std::vector<int32_t> new_index(nv, -1);
  std::vector<Vec3> kept;
  kept.reserve(nv);
  for (size_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    new_index[v] = static_cast<int32_t>(kept.size());
    kept.push_back(mesh.vertices[v]);
  }
  stats.unreferenced = static_cast<int64_t>(nv - kept.size()) - stats.merged;
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = new_index[static_cast<size_t>(v)];
  mesh.vertices = std::move(kept);
  return stats;
}

}  // namespace interlock::detail
