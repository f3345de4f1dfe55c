// K-subdivided ray parity and local shape analysis on constructed solids with exact answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "detail/ray_parity.h"
#include "interlock/load_mesh.h"
#include "interlock/sample_voxels.h"
#include "support/fixtures.h"

namespace interlock {
namespace {

TriMesh solid(RawMesh raw) { return test::checked_solid(std::move(raw)); }

GridSpec spec_at(Vec3 origin, double h, int nx, int ny, int nz, int k = 8) {
  GridSpec s;
  s.origin = origin;
  s.voxel_size = h;
  s.dims = {nx, ny, nz};
  s.subsamples_per_axis = k;
  return s;
}

/// Closed-set membership of a lattice point, given analytically: -1 outside, 0 on the
/// boundary, +1 in the interior.
using Oracle = std::function<int(Vec3)>;

/// Every lattice point agrees with the analytic solid: interior -> Inside, boundary ->
/// OnSurface, exterior -> Outside.
void expect_lattice_matches(const SampleLattice& lattice, const Oracle& oracle) {
  const auto d = lattice.spec.lattice_dims();
  const double s = lattice.spec.sample_spacing();
  int64_t mismatches = 0;
  for (int64_t k = 0; k < d[2]; ++k)
    for (int64_t j = 0; j < d[1]; ++j)
      for (int64_t i = 0; i < d[0]; ++i) {
        const Vec3 p = lattice.spec.origin + Vec3{double(i) * s, double(j) * s, double(k) * s};
        const int truth = oracle(p);
        const SampleState want = truth > 0 ? SampleState::Inside : (truth == 0 ? SampleState::OnSurface : SampleState::Outside);
        if (lattice.states[size_t(lattice.index(i, j, k))] != want && ++mismatches <= 5)
          ADD_FAILURE() << "lattice point (" << i << "," << j << "," << k << ") at (" << p.x << "," << p.y << "," << p.z
                        << "): got " << int(lattice.states[size_t(lattice.index(i, j, k))]) << ", want " << int(want);
      }
  EXPECT_EQ(mismatches, 0);
}

int box_oracle(Vec3 p, Vec3 lo, Vec3 hi) {
  bool interior = true;
  for (int a = 0; a < 3; ++a) {
    if (p[a] < lo[a] || p[a] > hi[a]) return -1;
    if (p[a] == lo[a] || p[a] == hi[a]) interior = false;
  }
  return interior ? 1 : 0;
}

/// 1-D trapezoid coverage of voxel [c, c+1]*h by the closed interval [lo, hi].
double coverage_1d(int cell, double h, int k, double origin, double lo, double hi) {
  double sum = 0;
  for (int a = 0; a <= k; ++a) {
    const double x = origin + (cell + double(a) / k) * h;
    if (x >= lo && x <= hi) sum += (a == 0 || a == k) ? 0.5 : 1.0;
  }
  return sum / k;
}

TEST(SampleVoxels, GridAlignedCubeIsExactlyItsVoxels) {
  TriMesh cube = solid(test::make_box({1, 1, 1}, {5, 5, 5}));
  const GridSpec spec = spec_at({0, 0, 0}, 1.0, 6, 6, 6);
  SampleLattice lattice = sample_lattice(cube, spec);
  expect_lattice_matches(lattice, [](Vec3 p) { return box_oracle(p, {1, 1, 1}, {5, 5, 5}); });
  VoxelGrid grid = analyze_voxels(lattice, {});
  EXPECT_EQ(grid.count(VoxelType::Full), 64);
  EXPECT_EQ(grid.count(VoxelType::Partial), 0);
  EXPECT_EQ(grid.count(VoxelType::Empty), 216 - 64);
  EXPECT_DOUBLE_EQ(grid.volume_mm3(), 64.0);
  const VoxelShape& corner = grid.cells[size_t(spec.cell_index(1, 1, 1))];
  EXPECT_FLOAT_EQ(corner.contact[kPosX], 1.0f);
  EXPECT_FLOAT_EQ(corner.contact[kNegX], 0.0f) << "the neighbour across the cube's face is empty";
}

TEST(SampleVoxels, CubeOffsetBySubVoxelAmounts) {
  const Vec3 lo{1.3, 0.75, 1.05}, hi{4.55, 3.2, 4.9};  // 0.75 lies on a lattice plane, the rest do not
  TriMesh cube = solid(test::make_box(lo, hi));
  const int k = 8;
  const GridSpec spec = spec_at({0, 0, 0}, 1.0, 6, 5, 6, k);
  SampleLattice lattice = sample_lattice(cube, spec);
  expect_lattice_matches(lattice, [&](Vec3 p) { return box_oracle(p, lo, hi); });
  VoxelGrid grid = analyze_voxels(lattice, {});
  int64_t full = 0, partial = 0;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x) {
        const double fx = coverage_1d(x, 1, k, 0, lo.x, hi.x), fy = coverage_1d(y, 1, k, 0, lo.y, hi.y),
                     fz = coverage_1d(z, 1, k, 0, lo.z, hi.z);
        // Strict interior exists iff each axis has a lattice coordinate strictly inside.
        auto strict = [&](int c, double l, double h) {
          for (int a = 0; a <= k; ++a) {
            const double t = c + double(a) / k;
            if (t > l && t < h) return true;
          }
          return false;
        };
        const bool nonempty = strict(x, lo.x, hi.x) && strict(y, lo.y, hi.y) && strict(z, lo.z, hi.z);
        const VoxelShape& v = grid.cells[size_t(spec.cell_index(x, y, z))];
        const double want = nonempty ? fx * fy * fz : 0.0;
        EXPECT_NEAR(v.volume, want, 1e-6) << x << "," << y << "," << z;
        if (!nonempty) {
          EXPECT_EQ(v.type, VoxelType::Empty);
        } else if (want == 1.0) {
          ++full;
        } else {
          ++partial;
        }
        if (v.type != VoxelType::Empty) {
          EXPECT_EQ(v.components, 1);
        }
      }
  EXPECT_EQ(grid.count(VoxelType::Full), full);
  EXPECT_EQ(grid.count(VoxelType::Partial), partial);
  EXPECT_EQ(full, 2 * 2 * 2);  // x cells 2..3, y cells 1..2, z cells 2..3
  EXPECT_EQ(full + partial, 4 * 4 * 4);
}

TEST(SampleVoxels, BoxWithAThroughHole) {
  // A 4x4x2 block of unit cells without its 2x2 centre column: genus 1.
  std::vector<std::array<int, 3>> cells;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        if (!(x >= 1 && x <= 2 && y >= 1 && y <= 2)) cells.push_back({x, y, z});
  auto in_frame = [](Vec3 p, Vec3 o) {
    const Vec3 q = p - o;
    const int outer = box_oracle(q, {0, 0, 0}, {4, 4, 2});
    if (outer < 0) return -1;
    const bool in_hole_open = q.x > 1 && q.x < 3 && q.y > 1 && q.y < 3;
    const bool on_hole_wall = (q.x >= 1 && q.x <= 3 && q.y >= 1 && q.y <= 3) && !in_hole_open;
    if (in_hole_open) return -1;
    if (on_hole_wall) return 0;
    return outer;
  };
  for (const Vec3 offset : {Vec3{1, 1, 1}, Vec3{1.3, 0.85, 1.1}}) {
    MeshCheck c = check_mesh(test::make_voxel_solid(cells, 1.0, offset), true, "frame", {});
    ASSERT_TRUE(c.mesh) << c.report.verdict;
    EXPECT_EQ(c.report.genus, 1);
    const GridSpec spec = spec_at({0, 0, 0}, 1.0, 6, 6, 4);
    SampleLattice lattice = sample_lattice(*c.mesh, spec);
    expect_lattice_matches(lattice, [&](Vec3 p) { return in_frame(p, offset); });
    VoxelGrid grid = analyze_voxels(lattice, {});
    // Aligned: exact. Offset: the lattice rule's error is a fraction of a sample layer.
    EXPECT_NEAR(grid.volume_mm3(), 24.0, offset.x == 1 ? 1e-12 : 0.03 * 24.0);
    if (offset.x == 1) {
      EXPECT_EQ(grid.count(VoxelType::Full), 24);
      EXPECT_EQ(grid.count(VoxelType::Partial), 0);
      EXPECT_EQ(grid.cells[size_t(spec.cell_index(2, 2, 1))].type, VoxelType::Empty);  // the hole
    } else {
      EXPECT_EQ(grid.count(VoxelType::Full), 0) << "every cell straddles a face when offset";
      EXPECT_GT(grid.count(VoxelType::Partial), 24);
    }
  }
}

TEST(SampleVoxels, RaysThroughVerticesAndEdgesOfARotatedCube) {
  // A cube turned 45 degrees about z with its vertices on lattice columns: every column
  // through a vertical edge or a vertex is a tie for the crossing rule.
  RawMesh m;
  const double c = 3.0, r = 2.0;  // centre, half-diagonal (multiples of the 1/8 spacing)
  m.vertices = {{c + r, c, 1}, {c, c + r, 1}, {c - r, c, 1}, {c, c - r, 1},
                {c + r, c, 4}, {c, c + r, 4}, {c - r, c, 4}, {c, c - r, 4}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  TriMesh cube = solid(m);
  SampleLattice lattice = sample_lattice(cube, spec_at({0, 0, 0}, 1.0, 6, 6, 5));
  expect_lattice_matches(lattice, [&](Vec3 p) {
    const double l1 = std::abs(p.x - c) + std::abs(p.y - c);
    if (l1 > r || p.z < 1 || p.z > 4) return -1;
    return (l1 == r || p.z == 1 || p.z == 4) ? 0 : 1;
  });
}

TEST(SampleVoxels, SphereAndTorusVolumeWithinOnePercentAtK8) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const double r = 10;
  TriMesh sphere = solid(test::make_sphere(r, 256, 128));
  TriMesh torus = solid(test::make_torus(10, 4, 256, 128));
  struct Case {
    const TriMesh* mesh;
    double analytic;
    Vec3 lo;
    double span;
  } cases[] = {{&sphere, 4.0 / 3.0 * std::numbers::pi * r * r * r, {-10, -10, -10}, 20},
               {&torus, 2 * std::numbers::pi * std::numbers::pi * 10 * 16, {-14, -14, -4}, 28}};
  for (const Case& cs : cases) {
    for (int trial = 0; trial < 3; ++trial) {
      const int n = 12;
      const double h = cs.span / (n - 0.5);
      const Vec3 origin = cs.lo - Vec3{h * (0.1 + 0.3 * jitter(rng)), h * (0.1 + 0.3 * jitter(rng)), h * (0.1 + 0.3 * jitter(rng))};
      const int nz = int(std::ceil((cs.mesh == &torus ? 8.0 : 20.0) / h + 0.5));
      VoxelGrid grid = sample_voxels(*cs.mesh, spec_at(origin, h, n, n, nz), {});
      EXPECT_NEAR(grid.volume_mm3(), cs.analytic, 0.01 * cs.analytic) << "trial " << trial;
    }
  }
}

TEST(SampleVoxels, TinyAndDisconnectedVoxels) {
  // Two thin slabs in one voxel, 0.3 apart in z: disconnected. A sliver poking 0.005 into
  // the voxel below the cube: tiny.
  RawMesh slabs = test::append(test::make_box({0.1, 0.1, 0.1}, {0.9, 0.9, 0.3}),
                               test::make_box({0.1, 0.1, 0.6}, {0.9, 0.9, 0.8}));
  VoxelGrid g = sample_voxels(solid(slabs), spec_at({0, 0, 0}, 1.0, 1, 1, 1), {});
  EXPECT_EQ(g.cells[0].components, 2);
  EXPECT_TRUE(g.cells[0].disconnected());
  EXPECT_FALSE(g.cells[0].tiny);

  TriMesh low = solid(test::make_box({0.4, 0.4, 0.96}, {0.6, 0.6, 1.9}));
  VoxelGrid t = sample_voxels(low, spec_at({0, 0, 0}, 1.0, 1, 1, 2), {});
  const VoxelShape& below = t.cells[0];
  EXPECT_EQ(below.type, VoxelType::Partial);
  EXPECT_TRUE(below.tiny) << below.volume;
  EXPECT_FALSE(t.cells[1].tiny);
  EXPECT_GT(below.contact[kPosZ], 0.0f);
  EXPECT_FLOAT_EQ(below.contact[kPosZ], t.cells[1].contact[kNegZ]) << "a shared face has one contact";
}

// A block sampled alone (the faces wholly above or wholly below it left out, whichever are
// more, as in Eq. (1)'s resampling) holds exactly the states of the same points in the
// whole lattice: the sphere and the torus, blocks one voxel wide at every height of a few
// columns, and wider blocks; both sides are left out at some height.
TEST(SampleVoxels, ABlockAloneMatchesTheWholeLattice) {
  TriMesh sphere = solid(test::make_sphere(10, 96, 48));
  TriMesh torus = solid(test::make_torus(10, 4, 96, 48));
  int blocks = 0, mixed = 0;
  for (const TriMesh* mesh : {&sphere, &torus}) {
    const double h = 2.3;
    const GridSpec spec = spec_at({-14.3, -14.1, -10.7}, h, 13, 13, 10);
    const SampleLattice whole = sample_lattice(*mesh, spec);
    std::vector<int32_t> faces(mesh->triangles.size());  // a list: the block may leave a side out
    for (size_t f = 0; f < faces.size(); ++f) faces[f] = int32_t(f);
    const int k = spec.subsamples_per_axis;
    for (int x = 2; x < 13; x += 3)
      for (int y = 1; y < 13; y += 4)
        for (int z0 = 0; z0 < 10; ++z0)
          for (int depth : {1, 3}) {
            const int z1 = std::min(10, z0 + depth);
            detail::LatticeBlock block;
            block.i = {int64_t(x) * k, int64_t(x + 1) * k};
            block.j = {int64_t(y) * k, int64_t(y + 1) * k};
            block.k = {int64_t(z0) * k, int64_t(z1) * k};
            const std::vector<SampleState> part = detail::sample_lattice_block(*mesh, &faces, spec, block);
            const int64_t ni = k + 1, nj = k + 1, nk = block.k[1] - block.k[0] + 1;
            ASSERT_EQ(int64_t(part.size()), ni * nj * nk);
            bool in = false, out = false;
            for (int64_t c = 0; c < nk; ++c)
              for (int64_t b = 0; b < nj; ++b)
                for (int64_t a = 0; a < ni; ++a) {
                  const SampleState s = part[size_t((c * nj + b) * ni + a)];
                  ASSERT_EQ(s, whole.states[size_t(whole.index(block.i[0] + a, block.j[0] + b, block.k[0] + c))])
                      << "block " << x << " " << y << " " << z0 << "+" << depth;
                  in = in || s != SampleState::Outside;
                  out = out || s == SampleState::Outside;
                }
            ++blocks;
            mixed += in && out;
          }
  }
  EXPECT_EQ(blocks, 2 * 4 * 3 * 10 * 2);
  EXPECT_GT(mixed, 40);  // blocks the surface crosses, not only empty or full ones
}

}  // namespace
}  // namespace interlock
