// Mesh saliency (Lee et al. 2005): uniform on a sphere, peaked on a bump, invariant to scale
// and rigid motion; the voxel saliency graph on a constructed grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "detail/gaussian_sums.h"
#include "detail/mean_curvature.h"
#include "interlock/parallel.h"
#include "interlock/random.h"
#include "interlock/load_mesh.h"
#include "interlock/mesh_saliency.h"
#include "interlock/saliency_graph.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh solid(RawMesh raw) { return test::checked_solid(std::move(raw)); }

/// A sphere with every vertex pushed out by a Gaussian bump of height `height` around +x.
TriMesh bumpy_sphere(double height) {
  RawMesh m = test::make_icosphere(10, 5);
  for (Vec3& p : m.vertices) {
    const Vec3 dir = p * (1.0 / norm(p));
    const double angle = std::acos(std::clamp(dir.x, -1.0, 1.0));
    p = dir * (10 + height * std::exp(-angle * angle / (2 * 0.12 * 0.12)));
  }
  return solid(m);
}

TEST(MeanCurvature, SphereIsOneOverRadius) {
  const TriMesh s = solid(test::make_sphere(5, 128, 64));
  const std::vector<double> h = detail::mean_curvature(s);
  std::vector<double> sorted = h;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(sorted[sorted.size() / 2], 0.2, 0.002);  // median: 1/R
  EXPECT_GT(sorted[sorted.size() / 20], 0.18);         // positive (convex) nearly everywhere
}

TEST(MeshSaliency, SphereIsNearlyUniform) {
  const MeshSaliency s = compute_mesh_saliency(solid(test::make_icosphere(10, 5)), {});
  const auto [lo, hi] = std::minmax_element(s.per_vertex.begin(), s.per_vertex.end());
  // With nothing to stand out, Itti's suppression damps every map: the saliency stays far
  // below a real feature's (compare the bump test, where the bump reaches about 1 or more).
  EXPECT_LT(*hi - *lo, 0.35f);
}

TEST(MeshSaliency, BumpIsTheMostSalient) {
  const TriMesh m = bumpy_sphere(0.8);
  const MeshSaliency s = compute_mesh_saliency(m, {});
  const size_t top = size_t(std::max_element(s.per_vertex.begin(), s.per_vertex.end()) - s.per_vertex.begin());
  const Vec3 p = m.vertices[top];
  const double angle = std::acos(std::clamp(p.x / norm(p), -1.0, 1.0));
  EXPECT_LT(angle, 0.4) << "max saliency at angle " << angle << " from the bump";
  EXPECT_GT(s.per_vertex[top], 0.9f);
  // The far side of the sphere is quiet.
  double far = 0;
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (m.vertices[v].x < -5) far = std::max(far, double(s.per_vertex[v]));
  EXPECT_LT(far, 0.5 * s.per_vertex[top]);
}

TEST(MeshSaliency, InvariantToUniformScaleAndRigidMotion) {
  const TriMesh m = bumpy_sphere(0.8);
  const MeshSaliency a = compute_mesh_saliency(m, {});
  // Scale by 7.5, turn 90 degrees about z (x -> y, y -> -x) and translate: the bounding
  // box's diagonal scales exactly, so eps does too.
  TriMesh moved = m;
  for (Vec3& p : moved.vertices) p = Vec3{-p.y, p.x, p.z} * 7.5 + Vec3{100, -40, 3};
  const MeshSaliency b = compute_mesh_saliency(moved, {});
  ASSERT_EQ(a.per_vertex.size(), b.per_vertex.size());
  float worst = 0;
  for (size_t v = 0; v < a.per_vertex.size(); ++v) worst = std::max(worst, std::abs(a.per_vertex[v] - b.per_vertex[v]));
  // Rounding of the moved coordinates flips a few points at a 2-sigma cut-off and a few
  // ties between neighbouring local maxima; the values agree to about 1% of their range.
  EXPECT_LT(worst, 0.02f);
  // A general rotation changes the axis-aligned box a little (eps is 0.3% of its diagonal),
  // so the values move slightly but the salient region stays.
  TriMesh turned = m;
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (Vec3& p : turned.vertices) p = Vec3{c * p.x - sn * p.z, p.y, sn * p.x + c * p.z};
  const MeshSaliency t = compute_mesh_saliency(turned, {});
  const size_t top_a = size_t(std::max_element(a.per_vertex.begin(), a.per_vertex.end()) - a.per_vertex.begin());
  EXPECT_GT(t.per_vertex[top_a], 0.7f * a.per_vertex[top_a]);
}

TEST(MeshSaliency, SubsetEvaluationAboveTheVertexBudget) {
  const TriMesh m = bumpy_sphere(0.8);
  SaliencyOptions o;
  o.max_vertices = m.vertices.size() / 4;
  const MeshSaliency s = compute_mesh_saliency(m, o);
  EXPECT_EQ(s.evaluated_vertices, o.max_vertices);
  const size_t top = size_t(std::max_element(s.per_vertex.begin(), s.per_vertex.end()) - s.per_vertex.begin());
  const Vec3 p = m.vertices[top];
  EXPECT_LT(std::acos(std::clamp(p.x / norm(p), -1.0, 1.0)), 0.4);
}

TEST(GaussianSums, EveryPairWithinReachAsTheDirectSumHasIt) {
  // Points on a wavy sheet and a ball, the cells two or three reaches wide and some points
  // on cell borders: each point's eight averages and its neighbour count against the sum
  // over every other point, within 1e-12 of the values' range (the weights of the narrow
  // widths come from powers of one exponential), and the counts exactly.
  const double eps = 0.05;
  std::vector<Vec3> points;
  std::vector<double> values;
  Rng rng(7);
  for (int i = 0; i < 1500; ++i) {
    const double x = rng.uniform() * 6, y = rng.uniform() * 4;
    points.push_back({x, y, 0.3 * std::sin(2 * x) * std::cos(3 * y)});
    values.push_back(std::sin(x + y));
  }
  for (int i = 0; i < 400; ++i) {
    Vec3 d{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    points.push_back(Vec3{3, 2, 2} + d * (1.0 / norm(d)));
    values.push_back(rng.uniform() * 4 - 2);
  }
  const double reach = 2 * detail::kSaliencySigmas.back() * eps;
  for (int i = 0; i < 30; ++i) {  // exactly on a cell border, and pairs exactly a reach apart
    points.push_back({reach * 2, 0.5 + 0.1 * i, 0});
    values.push_back(1);
    points.push_back({reach * 3, 0.5 + 0.1 * i, 0});
    values.push_back(-1);
  }
  const detail::LoopRunner serial = [](size_t n, const std::function<void(size_t)>& body) {
    for (size_t i = 0; i < n; ++i) body(i);
  };
  const detail::GaussianSums got = detail::gaussian_sums(points, values, eps, serial);
  ASSERT_EQ(got.g.size(), points.size());
  size_t most = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    std::array<double, 8> num{}, den{};
    uint32_t count = 0;
    for (size_t j = 0; j < points.size(); ++j) {
      const Vec3 d = points[i] - points[j];
      const double d2 = dot(d, d);
      count += d2 < reach * reach;
      // t in units of 2 eps^2, as the sums take it (points exactly 2 sigma apart are out).
      const double t = d2 * (1.0 / (2 * eps * eps));
      for (size_t k = 0; k < 8; ++k) {
        const double s2 = detail::kSaliencySigmas[k] * detail::kSaliencySigmas[k];
        if (!(t < 2 * s2)) continue;
        const double w = std::exp(-t / s2);
        num[k] += w * values[j];
        den[k] += w;
      }
    }
    EXPECT_EQ(got.neighbours[i], count) << i;
    most = std::max<size_t>(most, count);
    for (size_t k = 0; k < 8; ++k) EXPECT_NEAR(got.g[i][k], num[k] / den[k], 4e-12) << i << " sigma " << k;
  }
  EXPECT_GT(most, 100u);  // the sums do reach across cells
  // In parallel (the classes of cells, each on any thread): bit for bit the same.
  const detail::LoopRunner threads = [](size_t n, const std::function<void(size_t)>& body) { parallel_for(n, body, 2); };
  const detail::GaussianSums again = detail::gaussian_sums(points, values, eps, threads);
  EXPECT_EQ(again.g, got.g);
  EXPECT_EQ(again.neighbours, got.neighbours);
}

TEST(MeshSaliency, TheSameOnOneThreadAsOnAll) {
  // The pipeline runs it on one thread fewer than the machine has, beside the deformation:
  // every vertex's sums must come out bit for bit as on all threads, with or without the
  // subset (whose nearest-point lookups run in parallel too).
  const TriMesh m = bumpy_sphere(0.8);
  for (size_t budget : {size_t(50000), m.vertices.size() / 4}) {
    SaliencyOptions all, one;
    all.max_vertices = one.max_vertices = budget;
    one.max_threads = 1;
    const MeshSaliency a = compute_mesh_saliency(m, all), b = compute_mesh_saliency(m, one);
    EXPECT_EQ(a.per_vertex, b.per_vertex) << budget;
    EXPECT_EQ(a.mean_neighbours, b.mean_neighbours) << budget;
  }
}

TEST(SaliencyGraph, VoxelMeansAndProducts) {
  GridSpec spec;
  spec.origin = {0, 0, 0};
  spec.voxel_size = 1;
  spec.dims = {3, 1, 1};
  VoxelClasses classes;
  classes.roles = {CellRole::Boundary, CellRole::Boundary, CellRole::Internal};
  const std::vector<Vec3> vertices = {{0.5, 0.5, 0.5}, {0.2, 0.1, 0.9}, {1.5, 0.5, 0.5}, {2.5, 0.5, 0.5}};
  const std::vector<float> saliency = {1.0f, 3.0f, 1.0f, 9.0f};
  const SaliencyGraph g = build_saliency_graph(spec, classes, vertices, saliency);
  EXPECT_FLOAT_EQ(g.voxel_saliency[0], 1.0f);   // mean 2, the largest boundary voxel
  EXPECT_FLOAT_EQ(g.voxel_saliency[1], 0.5f);   // mean 1
  EXPECT_FLOAT_EQ(g.voxel_saliency[2], 0.0f);   // internal: not in the graph
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(g.edges[0].a, 0);
  EXPECT_EQ(g.edges[0].b, 1);
  EXPECT_FLOAT_EQ(g.edges[0].strength, 0.5f);
}

}  // namespace
}  // namespace interlock
