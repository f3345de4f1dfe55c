#include "interlock/classify_voxels.h"

#include <algorithm>

#include "detail/voxel_components.h"

namespace interlock {

Connection connection_of(float contact) {
  if (contact <= 0) return Connection::None;
  if (contact <= 0.05f) return Connection::Weak;
  if (contact <= 0.25f) return Connection::Normal;
  return Connection::Strong;
}

const char* connection_name(Connection c) {
  switch (c) {
    case Connection::None: return "none";
    case Connection::Weak: return "weak";
    case Connection::Normal: return "normal";
    case Connection::Strong: return "strong";
  }
  return "none";
}

namespace {

/// Boundary voxels that join internal regions which otherwise meet only along an edge (a
/// wall running diagonally through the grid steps from cell to cell, its internal cells
/// touching corner to corner): a voxel at least `bridge_min_volume` full, with no tiny
/// contact face, whose strong faces (contact > 0.25) touch internal voxels of two or more
/// different regions. All are found against the regions as first classified, then made
/// internal together, so the result does not depend on the order of the cells.
int64_t bridge_internal_regions(const VoxelGrid& grid, const ClassifyOptions& options, std::vector<CellRole>& roles) {
  const GridSpec& spec = grid.spec;
  std::vector<uint8_t> internal(roles.size());
  for (size_t c = 0; c < roles.size(); ++c) internal[c] = roles[c] == CellRole::Internal;
  const std::vector<int32_t> region = detail::label_regions(spec.dims, internal);
  std::vector<CellIndex> bridges;
  const auto& d = spec.dims;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex c = spec.cell_index(x, y, z);
        const VoxelShape& v = grid.cells[size_t(c)];
        if (roles[size_t(c)] != CellRole::Boundary || v.undesired() || v.volume < options.bridge_min_volume) continue;
        int32_t first = -1;
        bool two = false, thin_face = false;
        for (int dir = 0; dir < 6; ++dir) {
          const float a = v.contact[size_t(dir)];
          if (a > 0 && a <= options.tiny_contact) thin_face = true;
          int n[3] = {x, y, z};
          n[axis_of(dir)] += sign_of(dir);
          if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= d[0] || n[1] >= d[1] || n[2] >= d[2]) continue;
          const CellIndex nc = spec.cell_index(n[0], n[1], n[2]);
          if (!internal[size_t(nc)] || connection_of(face_contact(grid, c, dir, nc)) != Connection::Strong) continue;
          const int32_t r = region[size_t(nc)];
          if (first < 0) first = r;
          else if (r != first) two = true;
        }
        if (two && !thin_face) bridges.push_back(c);
      }
  for (CellIndex c : bridges) roles[size_t(c)] = CellRole::Internal;
  return int64_t(bridges.size());
}

}  // namespace

VoxelClasses classify_voxels(const VoxelGrid& grid, const ClassifyOptions& options) {
  const GridSpec& spec = grid.spec;
  const auto& d = spec.dims;
  VoxelClasses out;
  out.roles.assign(grid.cells.size(), CellRole::Outside);
  auto neighbour = [&](int x, int y, int z, int dir) -> const VoxelShape* {
    int c[3] = {x, y, z};
    c[axis_of(dir)] += sign_of(dir);
    if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= d[0] || c[1] >= d[1] || c[2] >= d[2]) return nullptr;
    return &grid.cells[size_t(spec.cell_index(c[0], c[1], c[2]))];
  };
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex c = spec.cell_index(x, y, z);
        const VoxelShape& v = grid.cells[size_t(c)];
        if (v.type == VoxelType::Empty) continue;
        bool internal = v.type == VoxelType::Full;
        if (!internal && v.volume >= options.internal_min_volume) {
          bool thin_face = false, full_neighbour = false;
          for (int dir = 0; dir < 6; ++dir) {
            const float a = v.contact[size_t(dir)];
            if (a > 0 && a <= options.tiny_contact) thin_face = true;
            const VoxelShape* n = neighbour(x, y, z, dir);
            if (n && n->type == VoxelType::Full) full_neighbour = true;
          }
          internal = !thin_face && full_neighbour;
        }
        out.roles[size_t(c)] = internal ? CellRole::Internal : CellRole::Boundary;
        out.full += v.type == VoxelType::Full;
        out.internal += internal;
        out.boundary += !internal;
      }
  out.bridges = bridge_internal_regions(grid, options, out.roles);
  out.internal += out.bridges;
  out.boundary -= out.bridges;
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        const CellIndex c = spec.cell_index(x, y, z);
        if (out.roles[size_t(c)] != CellRole::Boundary) continue;
        for (int dir = 0; dir < 6; ++dir) {
          int n[3] = {x, y, z};
          n[axis_of(dir)] += sign_of(dir);
          if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= d[0] || n[1] >= d[1] || n[2] >= d[2]) continue;
          const CellIndex nc = spec.cell_index(n[0], n[1], n[2]);
          if (out.roles[size_t(nc)] == CellRole::Outside) continue;
          // A boundary-boundary pair appears once: from the lower cell index.
          if (out.roles[size_t(nc)] == CellRole::Boundary && nc < c) continue;
          const float contact = grid.cells[size_t(c)].contact[size_t(dir)];
          out.shape_graph.push_back({c, nc, dir, contact, connection_of(contact)});
        }
      }
  return out;
}

float face_contact(const VoxelGrid& grid, CellIndex c, int d, CellIndex q) {
  return std::min(grid.cells[size_t(c)].contact[size_t(d)], grid.cells[size_t(q)].contact[size_t(d ^ 1)]);
}

}  // namespace interlock
