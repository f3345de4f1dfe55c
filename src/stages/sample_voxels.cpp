#include "interlock/sample_voxels.h"

#include <algorithm>

#include "detail/ray_parity.h"

namespace interlock {

int64_t VoxelGrid::count(VoxelType t) const {
  return std::count_if(cells.begin(), cells.end(), [&](const VoxelShape& v) { return v.type == t; });
}
int64_t VoxelGrid::count_tiny() const {
  return std::count_if(cells.begin(), cells.end(), [](const VoxelShape& v) { return v.tiny; });
}
int64_t VoxelGrid::count_disconnected() const {
  return std::count_if(cells.begin(), cells.end(), [](const VoxelShape& v) { return v.disconnected(); });
}
double VoxelGrid::volume_mm3() const {
  double sum = 0;
  for (const VoxelShape& v : cells) sum += v.volume;
  return sum * spec.voxel_size * spec.voxel_size * spec.voxel_size;
}

SampleLattice sample_lattice(const TriMesh& mesh, const GridSpec& spec) {
  const auto d = spec.lattice_dims();
  detail::LatticeBlock all;
  all.i = {0, d[0] - 1};
  all.j = {0, d[1] - 1};
  all.k = {0, d[2] - 1};
  SampleLattice lattice;
  lattice.spec = spec;
  lattice.states = detail::sample_lattice_block(mesh, nullptr, spec, all);
  return lattice;
}

VoxelShape analyze_voxel(const SampleLattice& lattice, int x, int y, int z, const SampleOptions& options) {
  const int k = lattice.spec.subsamples_per_axis;
  const int n = k + 1;
  const int64_t i0 = int64_t(x) * k, j0 = int64_t(y) * k, k0 = int64_t(z) * k;
  VoxelShape v;
  // Local copy of the voxel's points: 0 outside, 1 solid.
  std::vector<uint8_t> solid(size_t(n) * n * n);
  int64_t strictly_inside = 0, solid_count = 0;
  double weighted = 0;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const SampleState s = lattice.states[size_t(lattice.index(i0 + a, j0 + b, k0 + c))];
        const bool is_solid = s != SampleState::Outside;
        solid[size_t((c * n + b) * n + a)] = is_solid;
        if (s == SampleState::Inside) ++strictly_inside;
        if (is_solid) {
          ++solid_count;
          const double wa = (a == 0 || a == k) ? 0.5 : 1.0, wb = (b == 0 || b == k) ? 0.5 : 1.0,
                       wc = (c == 0 || c == k) ? 0.5 : 1.0;
          weighted += wa * wb * wc;
        }
      }
  if (strictly_inside == 0) return v;  // empty: at most touches the surface
  v.volume = float(weighted / (double(k) * k * k));
  v.type = solid_count == int64_t(n) * n * n ? VoxelType::Full : VoxelType::Partial;
  if (v.type == VoxelType::Full) v.volume = 1.0f;
  v.tiny = v.type == VoxelType::Partial && v.volume < options.tiny_volume;
  // Contact per face.
  for (int dir = 0; dir < 6; ++dir) {
    const int axis = axis_of(dir);
    const int fixed = sign_of(dir) > 0 ? k : 0;
    int count = 0;
    for (int q = 0; q < n; ++q)
      for (int p = 0; p < n; ++p) {
        int abc[3];
        abc[axis] = fixed;
        abc[(axis + 1) % 3] = p;
        abc[(axis + 2) % 3] = q;
        count += solid[size_t((abc[2] * n + abc[1]) * n + abc[0])];
      }
    v.contact[size_t(dir)] = float(count) / float(n * n);
  }
  // Connected pieces (BFS, 6-connected).
  std::vector<int32_t> queue;
  queue.reserve(solid.size());
  int components = 0;
  for (size_t start = 0; start < solid.size(); ++start) {
    if (solid[start] != 1) continue;
    ++components;
    solid[start] = 2;
    queue.clear();
    queue.push_back(int32_t(start));
    for (size_t h = 0; h < queue.size(); ++h) {
      const int32_t p = queue[h];
      const int a = p % n, b = (p / n) % n, c = p / (n * n);
      const int nb[6][3] = {{a + 1, b, c}, {a - 1, b, c}, {a, b + 1, c}, {a, b - 1, c}, {a, b, c + 1}, {a, b, c - 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n || q[2] < 0 || q[2] >= n) continue;
        const size_t qi = size_t((q[2] * n + q[1]) * n + q[0]);
        if (solid[qi] == 1) {
          solid[qi] = 2;
          queue.push_back(int32_t(qi));
        }
      }
    }
  }
  v.components = uint8_t(std::min(components, 255));
  return v;
}

VoxelGrid analyze_voxels(const SampleLattice& lattice, const SampleOptions& options) {
  VoxelGrid grid;
  grid.spec = lattice.spec;
  const auto& d = grid.spec.dims;
  grid.cells.resize(size_t(grid.spec.cell_count()));
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x)
        grid.cells[size_t(grid.spec.cell_index(x, y, z))] = analyze_voxel(lattice, x, y, z, options);
  // A face shared with an empty voxel is no contact, whatever its points say.
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        VoxelShape& v = grid.cells[size_t(grid.spec.cell_index(x, y, z))];
        for (int dir = 0; dir < 6; ++dir) {
          int c[3] = {x, y, z};
          c[axis_of(dir)] += sign_of(dir);
          const bool outside = c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= d[0] || c[1] >= d[1] || c[2] >= d[2];
          if (outside || grid.cells[size_t(grid.spec.cell_index(c[0], c[1], c[2]))].type == VoxelType::Empty)
            v.contact[size_t(dir)] = 0;
        }
      }
  return grid;
}

VoxelGrid sample_voxels(const TriMesh& mesh, const GridSpec& spec, const SampleOptions& options) {
  return analyze_voxels(sample_lattice(mesh, spec), options);
}

}  // namespace interlock
