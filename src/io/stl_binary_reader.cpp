// stl_binary_reader.cpp — binary STL by our own reader, as OpenMesh's STL reader reads it.
//
// OpenMesh welds the corners of a binary STL through a std::map of positions (1.5 s of a
// 1M-triangle load). This reads the same soup with a hash map: corners with equal
// coordinates (-0 equal to 0) become one vertex, numbered in order of first use, and a
// facet whose corners weld together is skipped — what OpenMesh's reader gives.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <unordered_map>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

struct CornerKey {
  std::array<uint32_t, 3> bits;
  bool operator==(const CornerKey& o) const { return bits == o.bits; }
};

struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = k.bits[0] * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) ^ (k.bits[1] * 0xC2B2AE3D27D4EB4Full);
    h ^= (h >> 31) ^ (k.bits[2] * 0x165667B19E3779F9ull);
    return size_t(h ^ (h >> 32));
  }
};

uint32_t bits_of(float f) {
  if (f == 0.0f) f = 0.0f;  // -0 and 0 are one position
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

}  // namespace

Result<ReadMesh> read_binary_stl(const std::string& path, const std::string& display_name) {
  static_assert(sizeof(float) == 4, "binary STL holds IEEE 754 binary32");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(size_t(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), std::streamsize(bytes.size()));
  if (!in) bytes.clear();
  if (bytes.size() < 84) return make_error(ErrorCode::InvalidInput, display_name + ": unreadable STL file");
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50 * uint64_t(n))
    return make_error(ErrorCode::InvalidInput, display_name + ": unreadable STL file (size changed while reading)");
  ReadMesh out;
  out.format = MeshFormat::Stl;
  out.weld_by_position = true;
  std::unordered_map<CornerKey, int64_t, CornerHash> index;
  index.reserve(size_t(n) / 2 + 16);
  out.mesh.triangles.reserve(n);
  for (uint32_t f = 0; f < n; ++f) {
    const char* record = bytes.data() + 84 + 50 * size_t(f) + 12;  // past the normal
    std::array<int64_t, 3> t{};
    for (int c = 0; c < 3; ++c) {
      float p[3];
      std::memcpy(p, record + 12 * c, 12);
      const CornerKey key{{bits_of(p[0]), bits_of(p[1]), bits_of(p[2])}};
      auto [it, inserted] = index.emplace(key, int64_t(out.mesh.vertices.size()));
      if (inserted) out.mesh.vertices.push_back({p[0], p[1], p[2]});
      t[size_t(c)] = it->second;
    }
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out.mesh.triangles.push_back(t);
  }
  if (out.mesh.triangles.empty())
    return make_error(ErrorCode::InvalidInput, display_name + ": no triangles: the STL file holds " +
                                                   std::to_string(out.mesh.vertices.size()) + " vertices and 0 faces");
  return out;
}

}  // namespace interlock::io
