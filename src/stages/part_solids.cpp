// part_solids.cpp — sub-cell ownership (clearance inset, outer extension), then meshing.
#include "interlock/part_solids.h"

#include <algorithm>
#include <cmath>

#include "detail/box_union_mesh.h"
#include "interlock/format_mm.h"
#include "interlock/parallel.h"

namespace interlock {

namespace {

/// One slab of the sub-cell grid along an axis: which voxel it lies in and on which side.
struct Slab {
  int cell;       ///< voxel coordinate (may be -1 or n: the ring around the grid)
  int8_t half;    ///< -1: the lower half of the voxel, +1: the upper half
  int8_t rim;     ///< -1 / +1: within g of the lower / upper face; 0 otherwise
};

struct Axis {
  std::vector<Slab> slabs;
  std::vector<double> planes;  ///< slabs.size() + 1 coordinates
};

Axis make_axis(double origin, double h, double g, int lo, int hi) {
  Axis axis;
  for (int i = lo; i <= hi; ++i) {
    const double base = origin + i * h;
    if (g > 0) {
      axis.planes.push_back(base);
      axis.slabs.push_back({i, -1, -1});
    }
    axis.planes.push_back(base + g);
    axis.slabs.push_back({i, -1, 0});
    axis.planes.push_back(base + 0.5 * h);
    axis.slabs.push_back({i, +1, 0});
    if (g > 0) {
      axis.planes.push_back(base + h - g);
      axis.slabs.push_back({i, +1, +1});
    }
  }
  axis.planes.push_back(origin + (hi + 1) * h);
  return axis;
}

}  // namespace

Result<std::vector<PartSolid>> build_part_solids(const GridSpec& grid, const PartLayout& layout,
                                                 const SolidOptions& options) {
  const double h = grid.voxel_size, c = options.clearance_mm;
  if (!std::isfinite(c) || c < 0 || c >= 0.5 * h)
    return make_error(ErrorCode::InvalidArgument, "the clearance (" + format_mm(c) +
                                                      " mm) must be at least 0 and below half the voxel size (" +
                                                      format_mm(h) + " mm)");
  const double g = 0.5 * c;
  const auto& dims = layout.dims;
  auto label = [&](int x, int y, int z) -> PartId {
    if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return 0;
    return layout.labels[size_t(layout.index(x, y, z))];
  };
  // Voxel box of every part.
  std::vector<std::array<int, 6>> box(size_t(layout.part_count), {dims[0], dims[1], dims[2], -1, -1, -1});
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const PartId k = label(x, y, z);
        if (k <= 0) continue;
        auto& b = box[size_t(k - 1)];
        const int q[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          b[size_t(a)] = std::min(b[size_t(a)], q[a]);
          b[size_t(a + 3)] = std::max(b[size_t(a + 3)], q[a]);
        }
      }
  for (int k = 1; k <= layout.part_count; ++k)
    if (box[size_t(k - 1)][3] < 0)
      return make_error(ErrorCode::Internal, "part " + std::to_string(k) + " has no voxels");

  const double delta = std::min(options.split_offset * h, 0.25 * (g > 0 ? g : 0.5 * h));
  std::vector<PartSolid> solids(size_t(layout.part_count));
  parallel_for(solids.size(), [&](size_t i) {
    const PartId k = PartId(i + 1);
    const auto& b = box[i];
    Axis axes[3];
    for (int a = 0; a < 3; ++a) axes[a] = make_axis(grid.origin[a], h, g, b[size_t(a)] - 1, b[size_t(a + 3)] + 1);
    detail::RectilinearOccupancy occ;
    for (int a = 0; a < 3; ++a) occ.planes[size_t(a)] = axes[a].planes;
    const size_t nx = axes[0].slabs.size(), ny = axes[1].slabs.size(), nz = axes[2].slabs.size();
    occ.occupied.assign(nx * ny * nz, 0);
    for (size_t iz = 0; iz < nz; ++iz)
      for (size_t iy = 0; iy < ny; ++iy)
        for (size_t ix = 0; ix < nx; ++ix) {
          const Slab* s[3] = {&axes[0].slabs[ix], &axes[1].slabs[iy], &axes[2].slabs[iz]};
          const int cx = s[0]->cell, cy = s[1]->cell, cz = s[2]->cell;
          const PartId own = label(cx, cy, cz);
          if (own != 0 && own != k) continue;
          // The voxels this sub-cell touches: own voxel + offsets along its sides (the rim
          // for the part's own voxels, the half for empty voxels).
          int side[3];
          for (int a = 0; a < 3; ++a) side[a] = own == k ? s[a]->rim : s[a]->half;
          bool mine = own == k, other = false;
          for (int t = 1; t < 8 && !other; ++t) {
            int q[3] = {cx, cy, cz};
            bool valid = true;
            for (int a = 0; a < 3; ++a)
              if (t & (1 << a)) {
                if (side[a] == 0) valid = false;
                q[a] += side[a];
              }
            if (!valid) continue;
            const PartId l = label(q[0], q[1], q[2]);
            if (l == k) mine = true;
            else if (l != 0) other = true;
          }
          occ.occupied[(iz * ny + iy) * nx + ix] = mine && !other;
        }
    detail::BoxUnionMesh m = detail::build_box_union_mesh(occ, delta);
    solids[i] = {std::move(m.mesh), m.nonmanifold_edges, m.split_vertices};
  });
  return solids;
}

}  // namespace interlock
