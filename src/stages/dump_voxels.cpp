#include "stages/dump_voxels.h"

#include <array>
#include <cstdio>
#include <memory>

namespace interlock {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

Error cannot_write(const std::string& path) {
  return make_error(ErrorCode::OutputFailure, "cannot write " + path);
}

}  // namespace

Status dump_voxels(const std::string& path, const VoxelGrid& grid, const VoxelClasses* classes) {
  using Rgb = std::array<int, 3>;
  struct Cube {
    Vec3 lo, hi;
    Rgb rgb;
  };
  std::vector<Cube> cubes;
  const GridSpec& spec = grid.spec;
  const double h = spec.voxel_size, inset = 0.05 * h;
  for (int z = 0; z < spec.dims[2]; ++z)
    for (int y = 0; y < spec.dims[1]; ++y)
      for (int x = 0; x < spec.dims[0]; ++x) {
        const CellIndex c = spec.cell_index(x, y, z);
        const VoxelShape& v = grid.cells[size_t(c)];
        if (v.type == VoxelType::Empty) continue;
        Rgb rgb{240, 150, 40};  // boundary / partial
        if (v.disconnected()) rgb = {220, 40, 40};
        else if (v.tiny) rgb = {40, 90, 220};
        else if (v.type == VoxelType::Full) rgb = {46, 160, 67};
        else if (classes && classes->roles[size_t(c)] == CellRole::Internal) rgb = {150, 215, 120};
        const Vec3 lo = spec.cell_min(x, y, z);
        cubes.push_back({lo + Vec3{inset, inset, inset}, lo + Vec3{h - inset, h - inset, h - inset}, rgb});
      }
  File f(std::fopen(path.c_str(), "w"));
  if (!f) return cannot_write(path);
  std::fprintf(f.get(),
               "ply\nformat ascii 1.0\ncomment interlock voxel classification: full green, internal "
               "light green, boundary orange, tiny blue, disconnected red\nelement vertex %zu\nproperty float x\n"
               "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
               cubes.size() * 8, cubes.size() * 12);
  for (const Cube& c : cubes)
    for (int i = 0; i < 8; ++i)
      std::fprintf(f.get(), "%.6g %.6g %.6g %d %d %d\n", (i & 1) ? c.hi.x : c.lo.x, (i & 2) ? c.hi.y : c.lo.y,
                   (i & 4) ? c.hi.z : c.lo.z, c.rgb[0], c.rgb[1], c.rgb[2]);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (size_t i = 0; i < cubes.size(); ++i)
    for (const auto& q : quads) {
      const size_t b = 8 * i;
      std::fprintf(f.get(), "3 %zu %zu %zu\n3 %zu %zu %zu\n", b + size_t(q[0]), b + size_t(q[1]), b + size_t(q[2]),
                   b + size_t(q[0]), b + size_t(q[2]), b + size_t(q[3]));
    }
  if (std::ferror(f.get())) return cannot_write(path);
  return Ok{};
}

Status dump_mesh(const std::string& path, const TriMesh& mesh) {
  File f(std::fopen(path.c_str(), "w"));
  if (!f) return cannot_write(path);
  std::fprintf(f.get(),
               "ply\nformat ascii 1.0\nelement vertex %zu\nproperty double x\nproperty double y\nproperty double z\n"
               "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
               mesh.vertices.size(), mesh.triangles.size());
  for (const Vec3& p : mesh.vertices) std::fprintf(f.get(), "%.17g %.17g %.17g\n", p.x, p.y, p.z);
  for (const auto& t : mesh.triangles) std::fprintf(f.get(), "3 %d %d %d\n", t[0], t[1], t[2]);
  if (std::ferror(f.get())) return cannot_write(path);
  return Ok{};
}

}  // namespace interlock
