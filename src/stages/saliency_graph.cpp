#include "interlock/saliency_graph.h"

#include <algorithm>
#include <cmath>

namespace interlock {

SaliencyGraph build_saliency_graph(const GridSpec& spec, const VoxelClasses& classes,
                                   const std::vector<Vec3>& vertices, const std::vector<float>& saliency) {
  SaliencyGraph g;
  const size_t cells = size_t(spec.cell_count());
  std::vector<double> sum(cells, 0.0);
  std::vector<int64_t> count(cells, 0);
  for (size_t v = 0; v < vertices.size(); ++v) {
    int c[3];
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      c[a] = int(std::floor((vertices[v][a] - spec.origin[a]) / spec.voxel_size));
      inside = inside && c[a] >= 0 && c[a] < spec.dims[size_t(a)];
    }
    if (!inside) continue;
    const size_t cell = size_t(spec.cell_index(c[0], c[1], c[2]));
    sum[cell] += saliency[v];
    ++count[cell];
  }
  g.voxel_saliency.assign(cells, 0.0f);
  float peak = 0;
  for (size_t c = 0; c < cells; ++c)
    if (classes.roles[c] == CellRole::Boundary && count[c] > 0) {
      g.voxel_saliency[c] = float(sum[c] / double(count[c]));
      peak = std::max(peak, g.voxel_saliency[c]);
    }
  if (peak > 0)
    for (float& s : g.voxel_saliency) s /= peak;
  for (int z = 0; z < spec.dims[2]; ++z)
    for (int y = 0; y < spec.dims[1]; ++y)
      for (int x = 0; x < spec.dims[0]; ++x) {
        const CellIndex a = spec.cell_index(x, y, z);
        if (classes.roles[size_t(a)] != CellRole::Boundary) continue;
        for (int dir : {kPosX, kPosY, kPosZ}) {  // each pair once, towards the larger index
          int n[3] = {x, y, z};
          n[axis_of(dir)] += 1;
          if (n[0] >= spec.dims[0] || n[1] >= spec.dims[1] || n[2] >= spec.dims[2]) continue;
          const CellIndex b = spec.cell_index(n[0], n[1], n[2]);
          if (classes.roles[size_t(b)] != CellRole::Boundary) continue;
          g.edges.push_back({a, b, g.voxel_saliency[size_t(a)] * g.voxel_saliency[size_t(b)]});
        }
      }
  std::sort(g.edges.begin(), g.edges.end(),
            [](const SaliencyEdge& p, const SaliencyEdge& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
  return g;
}

}  // namespace interlock
