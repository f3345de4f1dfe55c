// gaussian_sums.h — mesh saliency's Gaussian-weighted averages of curvature (Lee et al.
// 2005) at eight widths, every pair of points within reach weighed once for both.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "interlock/vec3.h"

namespace interlock::detail {

/// The widths, in eps: s and 2 s for each of the saliency's scales 2..6.
constexpr std::array<double, 8> kSaliencySigmas = {2, 3, 4, 5, 6, 8, 10, 12};

/// Runs body(0) .. body(n - 1), in any order and on any threads.
using LoopRunner = std::function<void(size_t n, const std::function<void(size_t)>& body)>;

struct GaussianSums {
  /// g[i][k] = sum_j w c_j / sum_j w, w = exp(-|x_i - x_j|^2 / (2 (sigma_k eps)^2)), over the
  /// points j (i itself included) closer than 2 sigma_k eps to x_i; 0 where there are none.
  std::vector<std::array<double, 8>> g;
  std::vector<uint32_t> neighbours;  ///< points closer than 2 sigma_8 eps, i itself included
};

/// The points are bucketed in cells as wide as the largest reach; each cell's pairs, and
/// its pairs with half of its 26 neighbours, are summed into both points. Cells are taken
/// in 27 classes (their coordinates mod 3): the cells of one class touch disjoint points
/// and run in parallel through `loop`, the classes one after another, so every point's
/// sums are added in one fixed order whatever the threads. The eight weights come from
/// three exponentials (exp(-t / 144) to the powers 4, 9, 16 and 36 for the widths 6, 4, 3
/// and 2; exp(-t / 100) squared twice for 5).
GaussianSums gaussian_sums(const std::vector<Vec3>& points, const std::vector<double>& values, double eps,
                           const LoopRunner& loop);

}  // namespace interlock::detail
