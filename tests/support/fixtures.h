// fixtures.h — constructed meshes and small helpers shared by the tests.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "interlock/grid.h"
#include "interlock/material_boxes.h"
#include "interlock/mesh.h"

namespace interlock::test {

/// A grid of unit voxels at the origin, K = 8 samples per edge.
inline GridSpec unit_grid(int nx, int ny, int nz) {
  GridSpec s;
  s.origin = {0, 0, 0};
  s.voxel_size = 1;
  s.dims = {nx, ny, nz};
  s.subsamples_per_axis = 8;
  return s;
}

/// A ball of voxels: the cells of an n^3 grid (x fastest) whose centres lie within
/// `radius` of the grid's middle (cell coordinates (n-1)/2).
inline std::vector<uint8_t> ball_cells(int n, double radius) {
  std::vector<uint8_t> m(size_t(n) * size_t(n) * size_t(n), 0);
  const double c = 0.5 * (n - 1);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        m[(size_t(z) * size_t(n) + size_t(y)) * size_t(n) + size_t(x)] =
            (x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c) <= radius * radius;
  return m;
}
/// Per cell (x fastest) its own unit box [x, x+1] x [y, y+1] x [z, z+1].
inline std::vector<MaterialBox> unit_cell_boxes(const std::array<int, 3>& dims) {
  std::vector<MaterialBox> boxes;
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) boxes.push_back({Vec3{double(x), double(y), double(z)}, Vec3{x + 1.0, y + 1.0, z + 1.0}});
  return boxes;
}

/// Axis-aligned box as 12 outward-oriented triangles (8 vertices).
RawMesh make_box(Vec3 min, Vec3 max);
/// Torus around z: major radius R, minor r, nu x nv quads split into triangles. Genus 1.
RawMesh make_torus(double major_radius, double minor_radius, int nu, int nv);
/// Icosphere of radius r: an icosahedron subdivided `levels` times, vertices on the sphere
/// (uniform triangles, no poles).
RawMesh make_icosphere(double radius, int levels);
/// UV sphere of radius r at the origin: nu segments around z, nv from pole to pole.
RawMesh make_sphere(double radius, int nu, int nv);
/// The boundary of a set of unit cubes (cells (x,y,z) of size `cell` at `origin`), as
/// outward quads split into triangles; vertices are not shared between quads (weld them).
/// The set must not have cells touching only along an edge or at a corner.
RawMesh make_voxel_solid(const std::vector<std::array<int, 3>>& cells, double cell, Vec3 origin);
/// Moves every vertex by `offset`.
RawMesh translated(RawMesh m, Vec3 offset);
/// Concatenates soups (indices of b shifted).
RawMesh append(RawMesh a, const RawMesh& b);
/// Reverses every face.
RawMesh flipped(RawMesh m);

/// The soup welded and checked as load_mesh would (ADD_FAILURE if it is not a valid solid).
TriMesh checked_solid(RawMesh raw);

/// Writers used to test the readers (formats the project never writes itself).
void write_ascii_stl(const std::string& path, const RawMesh& m);
void write_binary_stl(const std::string& path, const RawMesh& m);
void write_obj(const std::string& path, const RawMesh& m);
void write_off(const std::string& path, const RawMesh& m);
void write_ply(const std::string& path, const RawMesh& m, bool binary);
void write_text(const std::string& path, const std::string& text);
/// The file's bytes (empty when it cannot be read).
std::string read_file(const std::string& path);

/// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// True in the AddressSanitizer build: a test whose search alone runs a minute of counted
/// work skips there (5-6 times slower under ASan, and near the search's wall-clock net).
inline bool under_sanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
  return false;
#endif
}

/// How many seeds a many-seed test runs: `full`, or 2 under AddressSanitizer (every
/// seed is already covered by the release run; the sanitizer run looks for memory bugs).
inline int seeds_for_run(int full) { return under_sanitizer() && full > 2 ? 2 : full; }

/// The load scale that makes the mesh file's longest side `mm` long (Table 1's runs: 200).
double scale_to_longest(const std::string& path, double mm);

/// ../shared/data relative to the source tree, or empty when it is not there.
std::string shared_data_dir();

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
/// Runs the interlock binary (path compiled in) with the given arguments.
CommandResult run_interlock(const std::vector<std::string>& args);

}  // namespace interlock::test
