#include "stages/dump_voxels.h"

#include <algorithm>
#include <array>
#include <cmath>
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

namespace {

using Rgb = std::array<int, 3>;
struct Cube {
  Vec3 lo, hi;
  Rgb rgb;
};

/// A cube for cell (x, y, z), shrunk to 90% so neighbours stay apart.
Cube cell_cube(const GridSpec& spec, int x, int y, int z, Rgb rgb) {
  const double h = spec.voxel_size, inset = 0.05 * h;
  const Vec3 lo = spec.cell_min(x, y, z);
  return {lo + Vec3{inset, inset, inset}, lo + Vec3{h - inset, h - inset, h - inset}, rgb};
}

Status write_cubes(const std::string& path, const char* comment, const std::vector<Cube>& cubes) {
  File f(std::fopen(path.c_str(), "w"));
  if (!f) return cannot_write(path);
  std::fprintf(f.get(),
               "ply\nformat ascii 1.0\ncomment %s\nelement vertex %zu\nproperty float x\n"
               "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
               comment, cubes.size() * 8, cubes.size() * 12);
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

}  // namespace

Status dump_voxels(const std::string& path, const VoxelGrid& grid, const VoxelClasses* classes) {
  std::vector<Cube> cubes;
  const GridSpec& spec = grid.spec;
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
        cubes.push_back(cell_cube(spec, x, y, z, rgb));
      }
  return write_cubes(path,
                     "interlock voxel classification: full green, internal light green, boundary orange, tiny blue, "
                     "disconnected red",
                     cubes);
}

Status dump_parts(const std::string& path, const GridSpec& spec, const PartLayout& layout) {
  // A qualitative palette (Tableau 10), repeated for more parts.
  static const Rgb kPalette[] = {{78, 121, 167}, {242, 142, 43}, {225, 87, 89},  {118, 183, 178}, {89, 161, 79},
                                 {237, 201, 72}, {176, 122, 161}, {255, 157, 167}, {156, 117, 95}, {186, 176, 172}};
  std::vector<Cube> cubes;
  for (int z = 0; z < spec.dims[2]; ++z)
    for (int y = 0; y < spec.dims[1]; ++y)
      for (int x = 0; x < spec.dims[0]; ++x) {
        const PartId l = layout.labels[size_t(spec.cell_index(x, y, z))];
        if (l > 0) cubes.push_back(cell_cube(spec, x, y, z, kPalette[size_t(l - 1) % std::size(kPalette)]));
      }
  return write_cubes(path, "interlock parts: one colour per part, in disassembly order", cubes);
}

Status dump_saliency(const std::string& path, const TriMesh& mesh, const std::vector<float>& saliency) {
  File f(std::fopen(path.c_str(), "w"));
  if (!f) return cannot_write(path);
  float peak = 0;
  for (float s : saliency) peak = std::max(peak, s);
  std::fprintf(f.get(),
               "ply\nformat ascii 1.0\ncomment interlock mesh saliency (Lee et al. 2005): blue low, red high\n"
               "element vertex %zu\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
               "property uchar green\nproperty uchar blue\nproperty float saliency\nelement face %zu\n"
               "property list uchar int vertex_indices\nend_header\n",
               mesh.vertices.size(), mesh.triangles.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const double t = peak > 0 ? std::clamp(double(saliency[v]) / peak, 0.0, 1.0) : 0.0;
    // A blue-cyan-green-yellow-red ramp.
    const double r = std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0), g = std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0),
                 b = std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0);
    const Vec3 p = mesh.vertices[v];
    std::fprintf(f.get(), "%.9g %.9g %.9g %d %d %d %.6g\n", p.x, p.y, p.z, int(255 * r), int(255 * g), int(255 * b),
                 double(saliency[v]));
  }
  for (const auto& t : mesh.triangles) std::fprintf(f.get(), "3 %d %d %d\n", t[0], t[1], t[2]);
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
