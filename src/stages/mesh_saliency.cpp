#include "interlock/mesh_saliency.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "detail/gaussian_sums.h"
#include "detail/mean_curvature.h"
#include "interlock/parallel.h"

namespace interlock {
namespace {

struct Cloud {
  const std::vector<Vec3>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, uint32_t>;

constexpr std::array<double, 5> kScales = {2, 3, 4, 5, 6};  // in eps
constexpr int sigma_index(double s) {
  for (int i = 0; i < 8; ++i)
    if (detail::kSaliencySigmas[size_t(i)] == s) return i;
  return -1;
}

/// Normalise to [0, 1] and apply (1 - mean of the other local maxima)^2. A map whose whole
/// range is below `flat` (1% of the typical curvature) holds nothing but tessellation noise:
/// normalising it would blow the noise up to full scale, so it contributes zero.
void suppress(std::vector<double>& s, const TriMesh& mesh, double flat) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : s) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi - lo > flat)) {
    std::fill(s.begin(), s.end(), 0.0);
    return;
  }
  for (double& v : s) v = (v - lo) / (hi - lo);
  // A vertex is a local maximum when no 1-ring neighbour is larger.
  std::vector<uint8_t> is_max(s.size(), 1);
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      const size_t a = size_t(t[size_t(c)]), b = size_t(t[size_t((c + 1) % 3)]);
      if (s[a] < s[b]) is_max[a] = 0;
      if (s[b] < s[a]) is_max[b] = 0;
    }
  size_t global = size_t(std::max_element(s.begin(), s.end()) - s.begin());
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < s.size(); ++i)
    if (is_max[i] && i != global) {
      sum += s[i];
      ++count;
    }
  const double mean = count ? sum / double(count) : 0.0;
  const double factor = (1.0 - mean) * (1.0 - mean);
  for (double& v : s) v *= factor;
}

}  // namespace

MeshSaliency compute_mesh_saliency(const TriMesh& mesh, const SaliencyOptions& options) {
  MeshSaliency out;
  const size_t nv = mesh.vertices.size();
  out.per_vertex.assign(nv, 0.0f);
  if (nv == 0) return out;
  const Box3 box = bounding_box(mesh.vertices);
  const double eps = options.epsilon_fraction * norm(box.size());
  out.epsilon_mm = eps;
  std::vector<double> curvature = detail::mean_curvature(mesh);
  // Robustness: a sliver or a needle vertex of a decimated mesh has a curvature orders of
  // magnitude beyond the rest, which would become the one peak that every normalised map
  // is scaled to. Clamp to the 0.5%..99.5% quantiles first.
  {
    std::vector<double> sorted = curvature;
    const size_t lo = sorted.size() / 200, hi = sorted.size() - 1 - sorted.size() / 200;
    std::nth_element(sorted.begin(), sorted.begin() + long(lo), sorted.end());
    const double q_lo = sorted[lo];
    std::nth_element(sorted.begin(), sorted.begin() + long(hi), sorted.end());
    const double q_hi = sorted[hi];
    for (double& c : curvature) c = std::clamp(c, q_lo, q_hi);
  }

  // The vertices the sums run over: all, or max_vertices of them evenly spread over the
  // vertex order (index floor(t * nv / max_vertices)).
  const size_t budget = std::max<size_t>(1, options.max_vertices);
  const bool subset = nv > budget;
  std::vector<Vec3> points;
  std::vector<double> point_curvature;
  for (size_t t = 0, count = subset ? budget : nv; t < count; ++t) {
    const size_t i = subset ? size_t(double(t) * double(nv) / double(budget)) : t;
    points.push_back(mesh.vertices[i]);
    point_curvature.push_back(curvature[i]);
  }
  out.evaluated_vertices = points.size();

  // G(C, sigma) for the eight sigmas at every evaluated point.
  const detail::LoopRunner loop = [&](size_t n, const std::function<void(size_t)>& body) {
    if (options.loops)
      options.loops->parallel_for(n, body, options.max_threads);
    else
      parallel_for(n, body, options.max_threads);
  };
  const detail::GaussianSums sums = detail::gaussian_sums(points, point_curvature, eps, loop);
  const std::vector<std::array<double, 8>>& g = sums.g;
  const std::vector<uint32_t>& neighbours = sums.neighbours;
  double total_neighbours = 0;
  for (size_t n : neighbours) total_neighbours += double(n);
  out.mean_neighbours = total_neighbours / double(points.size());

  // Each scale's map on the full vertex set (a vertex takes its nearest evaluated point).
  std::vector<uint32_t> nearest(nv);
  if (!subset) {
    for (size_t i = 0; i < nv; ++i) nearest[i] = uint32_t(i);
  } else {
    Cloud cloud{&points};
    Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
    loop(nv, [&](size_t i) {
      uint32_t idx = 0;
      double d2 = 0;
      const double q[3] = {mesh.vertices[i].x, mesh.vertices[i].y, mesh.vertices[i].z};
      tree.knnSearch(q, 1, &idx, &d2);
      nearest[i] = idx;
    });
  }
  std::vector<double> magnitudes(curvature.size());
  for (size_t i = 0; i < curvature.size(); ++i) magnitudes[i] = std::abs(curvature[i]);
  std::nth_element(magnitudes.begin(), magnitudes.begin() + long(magnitudes.size() / 2), magnitudes.end());
  const double flat = 0.01 * magnitudes[magnitudes.size() / 2];
  std::vector<double> total(nv, 0.0), scale_map(nv);
  for (double s : kScales) {
    const size_t a = size_t(sigma_index(s)), b = size_t(sigma_index(2 * s));
    for (size_t i = 0; i < nv; ++i) scale_map[i] = std::abs(g[nearest[i]][a] - g[nearest[i]][b]);
    suppress(scale_map, mesh, flat);
    for (size_t i = 0; i < nv; ++i) total[i] += scale_map[i];
  }
  for (size_t i = 0; i < nv; ++i) out.per_vertex[i] = float(total[i]);
  return out;
}

}  // namespace interlock
