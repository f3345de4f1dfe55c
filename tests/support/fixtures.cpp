#include "support/fixtures.h"

#include <gtest/gtest.h>

#include "interlock/load_mesh.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <stdexcept>

namespace interlock::test {

RawMesh make_box(Vec3 lo, Vec3 hi) {
  RawMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Outward counter-clockwise quads, split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

RawMesh make_torus(double R, double r, int nu, int nv) {
  RawMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                            r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<int64_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

RawMesh make_sphere(double radius, int nu, int nv) {
  RawMesh m;
  m.vertices.push_back({0, 0, -radius});
  for (int j = 1; j < nv; ++j) {
    const double th = std::numbers::pi * j / nv - std::numbers::pi / 2;
    for (int i = 0; i < nu; ++i) {
      const double ph = 2 * std::numbers::pi * i / nu;
      m.vertices.push_back({radius * std::cos(th) * std::cos(ph), radius * std::cos(th) * std::sin(ph), radius * std::sin(th)});
    }
  }
  m.vertices.push_back({0, 0, radius});
  auto ring = [&](int j, int i) { return int64_t(1 + (j - 1) * nu + (i % nu)); };
  const int64_t top = int64_t(m.vertices.size()) - 1;
  for (int i = 0; i < nu; ++i) m.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
  for (int j = 1; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)});
    }
  for (int i = 0; i < nu; ++i) m.triangles.push_back({top, ring(nv - 1, i), ring(nv - 1, i + 1)});
  return m;
}

RawMesh make_icosphere(double radius, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  RawMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int64_t, int64_t>, int64_t> mid;
    auto middle = [&](int64_t a, int64_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[size_t(a)] + m.vertices[size_t(b)]) * 0.5);
      return mid[key] = int64_t(m.vertices.size()) - 1;
    };
    std::vector<std::array<int64_t, 3>> next;
    for (const auto& f : m.triangles) {
      const int64_t ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  for (Vec3& p : m.vertices) p = p * (radius / norm(p));
  return m;
}

RawMesh make_voxel_solid(const std::vector<std::array<int, 3>>& cells, double cell, Vec3 origin) {
  auto occupied = [&](int x, int y, int z) {
    for (const auto& c : cells)
      if (c[0] == x && c[1] == y && c[2] == z) return true;
    return false;
  };
  RawMesh m;
  for (const auto& c : cells)
    for (int d = 0; d < 6; ++d) {
      const int axis = d >> 1, sgn = (d & 1) ? -1 : 1;
      int n[3] = {c[0], c[1], c[2]};
      n[axis] += sgn;
      if (occupied(n[0], n[1], n[2])) continue;
      // Quad on the face: corners (0,0),(1,0),(1,1),(0,1) in axes (axis+1, axis+2), CCW
      // seen from outside for +axis, reversed for -axis (TOOLCHAIN.md 5.3).
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      if (sgn < 0) std::swap(uv[1], uv[3]);
      const auto base = int64_t(m.vertices.size());
      for (const auto& q : uv) {
        double p[3] = {double(c[0]), double(c[1]), double(c[2])};
        p[axis] += sgn > 0 ? 1 : 0;
        p[u] += q[0];
        p[v] += q[1];
        m.vertices.push_back({origin.x + p[0] * cell, origin.y + p[1] * cell, origin.z + p[2] * cell});
      }
      m.triangles.push_back({base, base + 1, base + 2});
      m.triangles.push_back({base, base + 2, base + 3});
    }
  return m;
}

RawMesh translated(RawMesh m, Vec3 offset) {
  for (Vec3& p : m.vertices) p = p + offset;
  return m;
}

TriMesh checked_solid(RawMesh raw) {
  MeshCheck c = check_mesh(std::move(raw), /*weld=*/true, "fixture", {});
  if (!c.mesh) {
    ADD_FAILURE() << "fixture is not a valid solid: " << c.report.verdict;
    return TriMesh{};
  }
  return *c.mesh;
}

RawMesh append(RawMesh a, const RawMesh& b) {
  const auto off = static_cast<int64_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return a;
}

RawMesh flipped(RawMesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

namespace {
Vec3 normal_of(const RawMesh& m, const std::array<int64_t, 3>& t) {
  const Vec3 a = m.vertices[static_cast<size_t>(t[0])], b = m.vertices[static_cast<size_t>(t[1])],
             c = m.vertices[static_cast<size_t>(t[2])];
  Vec3 n = cross(b - a, c - a);
  const double l = norm(n);
  return l > 0 ? n * (1 / l) : n;
}
}  // namespace

void write_ascii_stl(const std::string& path, const RawMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    const Vec3 n = normal_of(m, t);
    out << "facet normal " << n.x << " " << n.y << " " << n.z << "\n outer loop\n";
    for (int64_t v : t) {
      const Vec3 p = m.vertices[static_cast<size_t>(v)];
      out << "  vertex " << p.x << " " << p.y << " " << p.z << "\n";
    }
    out << " endloop\nendfacet\n";
  }
  out << "endsolid test\n";
}

void write_binary_stl(const std::string& path, const RawMesh& m) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = {};
  out.write(header, 80);
  const auto n = static_cast<uint32_t>(m.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const Vec3 nn = normal_of(m, t);
    float rec[12] = {static_cast<float>(nn.x), static_cast<float>(nn.y), static_cast<float>(nn.z)};
    for (int c = 0; c < 3; ++c) {
      const Vec3 p = m.vertices[static_cast<size_t>(t[static_cast<size_t>(c)])];
      rec[3 + 3 * c] = static_cast<float>(p.x);
      rec[4 + 3 * c] = static_cast<float>(p.y);
      rec[5 + 3 * c] = static_cast<float>(p.z);
    }
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

void write_obj(const std::string& path, const RawMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  for (const Vec3& p : m.vertices) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

void write_off(const std::string& path, const RawMesh& m) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const Vec3& p : m.vertices) out << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

void write_ply(const std::string& path, const RawMesh& m, bool binary) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "element vertex " << m.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << m.triangles.size() << "\nproperty list uchar int vertex_indices\n"
      << "property uchar red\nend_header\n";
  if (!binary) {
    out.precision(9);
    for (const Vec3& p : m.vertices) out << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << " 7\n";
    return;
  }
  for (const Vec3& p : m.vertices) {
    const float f[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    out.write(reinterpret_cast<const char*>(f), sizeof f);
  }
  for (const auto& t : m.triangles) {
    const unsigned char count = 3, red = 7;
    out.write(reinterpret_cast<const char*>(&count), 1);
    for (int64_t v : t) {
      const auto i = static_cast<int32_t>(v);
      out.write(reinterpret_cast<const char*>(&i), 4);
    }
    out.write(reinterpret_cast<const char*>(&red), 1);
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "interlock-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
  std::filesystem::remove_all(path_, ec);
}

std::string shared_data_dir() {
  const std::filesystem::path dir = std::filesystem::path(INTERLOCK_SOURCE_DIR) / ".." / "shared" / "data";
  return std::filesystem::is_directory(dir) ? std::filesystem::canonical(dir).string() : std::string();
}

CommandResult run_interlock(const std::vector<std::string>& args) {
  TempDir dir;
  const std::string out_path = dir.file("stdout"), err_path = dir.file("stderr");
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* o = std::freopen(out_path.c_str(), "w", stdout);
    std::FILE* e = std::freopen(err_path.c_str(), "w", stderr);
    if (!o || !e) _exit(127);
    std::vector<char*> argv;
    std::string exe = INTERLOCK_BINARY;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

double scale_to_longest(const std::string& path, double mm) {
  const Vec3 s = check_mesh_file(path, LoadOptions{}).report.bbox_mm.size();
  return mm / std::max({s.x, s.y, s.z});
}

}  // namespace interlock::test
