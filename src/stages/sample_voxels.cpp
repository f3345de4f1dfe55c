#include "interlock/sample_voxels.h"

#include <algorithm>

#include "detail/ray_parity.h"
#include "detail/voxel_components.h"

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
  // First pass: counts only. Most voxels are empty or full and need nothing more.
  int64_t strictly_inside = 0, solid_count = 0;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b) {
      const SampleState* row = &lattice.states[size_t(lattice.index(i0, j0 + b, k0 + c))];
      for (int a = 0; a < n; ++a) {
        strictly_inside += row[a] == SampleState::Inside;
        solid_count += row[a] != SampleState::Outside;
      }
    }
  if (strictly_inside == 0) return v;  // empty: at most touches the surface
  if (solid_count == int64_t(n) * n * n) {
    v.type = VoxelType::Full;
    v.volume = 1.0f;
    v.components = 1;
    v.contact.fill(1.0f);
    v.corners = 0xFF;
    return v;
  }
  // Partial: weighted volume, face contacts, connected pieces.
  thread_local std::vector<uint8_t> solid;
  solid.assign(size_t(n) * n * n, 0);
  double weighted = 0;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b) {
      const SampleState* row = &lattice.states[size_t(lattice.index(i0, j0 + b, k0 + c))];
      const double wbc = ((b == 0 || b == k) ? 0.5 : 1.0) * ((c == 0 || c == k) ? 0.5 : 1.0);
      for (int a = 0; a < n; ++a) {
        if (row[a] == SampleState::Outside) continue;
        solid[size_t((c * n + b) * n + a)] = 1;
        weighted += wbc * ((a == 0 || a == k) ? 0.5 : 1.0);
      }
    }
  v.type = VoxelType::Partial;
  for (int i = 0; i < 8; ++i)
    if (lattice.solid(i0 + (i & 1) * k, j0 + ((i >> 1) & 1) * k, k0 + ((i >> 2) & 1) * k)) v.corners |= uint8_t(1u << i);
  v.volume = float(weighted / (double(k) * k * k));
  v.tiny = v.volume < options.tiny_volume;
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
  // Connected pieces (6-connected).
  thread_local std::vector<int32_t> label;
  const int components = detail::label_components(solid, n, label);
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
