// The sampler's inside/outside agrees with CGAL's Side_of_triangle_mesh (exact predicates)
// on 100,000 random lattice points of every shared model.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "cgal/surface_ops.h"
#include "interlock/load_mesh.h"
#include "interlock/sample_voxels.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

class RayParityOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(RayParityOracle, AgreesWithSideOfTriangleMesh) {
  const std::string dir = test::shared_data_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data is absent: oracle test skipped";
  auto loaded = load_mesh(dir + "/models/" + GetParam(), {});
  ASSERT_TRUE(loaded) << loaded.error().message;
  const TriMesh& mesh = loaded.value().mesh;
  const Box3 box = loaded.value().report.bbox_mm;
  const Vec3 size = box.size();
  const double longest = std::max({size.x, size.y, size.z});
  std::mt19937_64 rng(std::hash<std::string>{}(GetParam()));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GridSpec spec;
  spec.subsamples_per_axis = 8;
  spec.voxel_size = longest / (12 - 0.2 - 0.6 * unit(rng));
  for (int a = 0; a < 3; ++a) {
    spec.dims[size_t(a)] = int(std::ceil(size[a] / spec.voxel_size + 0.1));
    const double slack = spec.dims[size_t(a)] * spec.voxel_size - size[a];
    spec.origin[a] = box.min[a] - slack * (0.2 + 0.6 * unit(rng));
  }
  const SampleLattice lattice = sample_lattice(mesh, spec);
  const auto d = spec.lattice_dims();
  const double s = spec.sample_spacing();
  std::vector<Vec3> points;
  std::vector<SampleState> ours;
  // Half the points anywhere in the lattice, half within two samples of the surface, where
  // mistakes would be.
  std::uniform_int_distribution<int64_t> pick(0, int64_t(lattice.states.size()) - 1);
  std::vector<int64_t> near_surface;
  for (int64_t k = 0; k < d[2]; ++k)
    for (int64_t j = 0; j < d[1]; ++j)
      for (int64_t i = 1; i < d[0]; ++i)
        if (lattice.states[size_t(lattice.index(i, j, k))] != lattice.states[size_t(lattice.index(i - 1, j, k))])
          near_surface.push_back(lattice.index(i, j, k));
  ASSERT_FALSE(near_surface.empty());
  std::uniform_int_distribution<size_t> pick_near(0, near_surface.size() - 1);
  for (int n = 0; n < 100000; ++n) {
    const int64_t idx = n % 2 ? pick(rng) : near_surface[pick_near(rng)];
    const int64_t i = idx % d[0], j = (idx / d[0]) % d[1], k = idx / (d[0] * d[1]);
    points.push_back(spec.origin + Vec3{double(i) * s, double(j) * s, double(k) * s});
    ours.push_back(lattice.states[size_t(idx)]);
  }
  const std::vector<int8_t> truth = cgal::side_of_mesh(mesh, points);
  int64_t mismatches = 0, boundary = 0, inside = 0;
  for (size_t n = 0; n < points.size(); ++n) {
    if (truth[n] == 0 || ours[n] == SampleState::OnSurface) {
      ++boundary;
      continue;
    }
    inside += truth[n] > 0;
    if ((truth[n] > 0) != (ours[n] == SampleState::Inside)) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0) << GetParam();
  EXPECT_LT(boundary, 10) << "general-position models have (almost) no lattice point on the surface";
  EXPECT_GT(inside, 10000);
}

std::vector<std::string> model_files() {
  std::vector<std::string> names = {"duck.glb", "duck.obj", "bimba.obj", "max_planck.obj", "bunny.obj",
                                    "rabbit.off", "buddha_head.obj", "vase.obj", "pumpkin.obj", "ring.obj",
                                    "ball.off", "torus.stl", "fertility.off", "fixed_top.ply"};
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllModels, RayParityOracle, ::testing::ValuesIn(model_files()), [](const auto& param_info) {
  std::string n = param_info.param;
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
});

}  // namespace
}  // namespace interlock
