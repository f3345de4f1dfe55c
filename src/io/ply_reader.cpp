// ply_reader.cpp — our own PLY reader (ASCII, binary little and big endian), in place of
// OpenMesh's: the fuzzer found a crash and a hang in OpenMesh's PLY header parsing within
// a minute each, and every read here is bounds-checked against the bytes in the file.
//
// What is read: the "vertex" element's x, y, z (any scalar type) and the "face" element's
// "vertex_indices" (or "vertex_index") list, fan-triangulated; every other element and
// property is parsed and skipped. Indices are passed on unchecked (load_mesh checks them).
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

enum class Kind { Int, Uint, Float };
struct Scalar {
  Kind kind = Kind::Int;
  int bytes = 0;  // 0: unknown type
};

Scalar scalar_type(const std::string& t) {
  if (t == "char" || t == "int8") return {Kind::Int, 1};
  if (t == "uchar" || t == "uint8") return {Kind::Uint, 1};
  if (t == "short" || t == "int16") return {Kind::Int, 2};
  if (t == "ushort" || t == "uint16") return {Kind::Uint, 2};
  if (t == "int" || t == "int32") return {Kind::Int, 4};
  if (t == "uint" || t == "uint32") return {Kind::Uint, 4};
  if (t == "float" || t == "float32") return {Kind::Float, 4};
  if (t == "double" || t == "float64") return {Kind::Float, 8};
  return {};
}

struct Property {
  std::string name;
  bool list = false;
  Scalar count, item;  // item is the scalar type of a plain property
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

constexpr uint64_t kMaxListLength = 1u << 16;  // corners of one face

/// Reads values from the body: text tokens or binary scalars, never past the end.
class Body {
 public:
  Body(const std::string& data, size_t at, bool ascii, bool big_endian)
      : data_(data), at_(at), ascii_(ascii), big_(big_endian) {}

  /// The next value of type t; false at the end of the data or on a malformed token.
  bool next(const Scalar& t, double& v) {
    if (ascii_) {
      while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
      if (at_ >= data_.size()) return false;
      size_t end = at_;
      while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
      if (end - at_ > 64) return false;
      char token[65];
      std::memcpy(token, data_.data() + at_, end - at_);
      token[end - at_] = '\0';
      char* stop = nullptr;
      v = std::strtod(token, &stop);
      if (stop != token + (end - at_)) return false;
      at_ = end;
      return true;
    }
    if (data_.size() - at_ < size_t(t.bytes)) return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + at_, size_t(t.bytes));
    at_ += size_t(t.bytes);
    if ((std::endian::native == std::endian::big) != big_)
      for (int i = 0; i < t.bytes / 2; ++i) std::swap(b[i], b[t.bytes - 1 - i]);
    switch (t.bytes) {
      case 1: v = t.kind == Kind::Int ? double(int8_t(b[0])) : double(b[0]); break;
      case 2: {
        uint16_t u;
        std::memcpy(&u, b, 2);
        v = t.kind == Kind::Int ? double(int16_t(u)) : double(u);
        break;
      }
      case 4: {
        uint32_t u;
        std::memcpy(&u, b, 4);
        if (t.kind == Kind::Float) {
          float f;
          std::memcpy(&f, &u, 4);
          v = double(f);
        } else {
          v = t.kind == Kind::Int ? double(int32_t(u)) : double(u);
        }
        break;
      }
      default: {
        std::memcpy(&v, b, 8);
        break;
      }
    }
    return true;
  }
  size_t left() const { return data_.size() - at_; }

 private:
  const std::string& data_;
  size_t at_;
  bool ascii_, big_;
};

Error invalid(const std::string& name, const std::string& what) {
  return make_error(ErrorCode::InvalidInput, name + ": " + what);
}

}  // namespace

Result<ReadMesh> read_ply(const std::string& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.compare(0, 4, "ply\n") != 0 && data.compare(0, 5, "ply\r\n") != 0)
    return invalid(name, "not a PLY file: no 'ply' magic line");
  // The header: lines up to "end_header".
  std::vector<Element> elements;
  bool ascii = false, big = false, have_format = false, ended = false;
  size_t at = data.find('\n') + 1;
  while (at < data.size() && !ended) {
    size_t eol = data.find('\n', at);
    if (eol == std::string::npos) break;
    std::string line = data.substr(at, eol - at);
    at = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w == "end_header") {
      ended = true;
    } else if (w == "format") {
      std::string f, version;
      words >> f >> version;
      if (f == "ascii") ascii = true;
      else if (f == "binary_little_endian") big = false;
      else if (f == "binary_big_endian") big = true;
      else return invalid(name, "malformed PLY: unknown format '" + f.substr(0, 40) + "'");
      have_format = true;
    } else if (w == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      char* stop = nullptr;
      const unsigned long long n = std::strtoull(count.c_str(), &stop, 10);
      if (count.empty() || *stop != '\0' || count[0] == '-')
        return invalid(name, "malformed PLY: element '" + e.name.substr(0, 40) + "' has count '" + count.substr(0, 40) + "'");
      e.count = n;
      elements.push_back(std::move(e));
    } else if (w == "property") {
      if (elements.empty()) return invalid(name, "malformed PLY: a property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string ct, it;
        words >> ct >> it >> p.name;
        p.list = true;
        p.count = scalar_type(ct);
        p.item = scalar_type(it);
        if (p.count.bytes == 0 || p.item.bytes == 0 || p.count.kind == Kind::Float)
          return invalid(name, "malformed PLY: bad list property types '" + ct.substr(0, 20) + " " + it.substr(0, 20) + "'");
      } else {
        words >> p.name;
        p.item = scalar_type(type);
        if (p.item.bytes == 0) return invalid(name, "malformed PLY: unknown property type '" + type.substr(0, 40) + "'");
      }
      elements.back().properties.push_back(std::move(p));
    } else if (w != "comment" && w != "obj_info" && !w.empty()) {
      return invalid(name, "malformed PLY: unknown header line '" + line.substr(0, 40) + "'");
    }
  }
  if (!ended) return invalid(name, "malformed PLY: no 'end_header' line");
  if (!have_format) return invalid(name, "malformed PLY: no 'format' line");

  ReadMesh out;
  out.format = MeshFormat::Ply;
  Body body(data, at, ascii, big);
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, corners = -1;
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const Property& p = e.properties[i];
      if (is_vertex && !p.list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') xyz[p.name[0] - 'x'] = int(i);
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) corners = int(i);
    }
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      return invalid(name, "malformed PLY: the vertex element has no x, y and z");
    if (is_face && corners < 0) return invalid(name, "malformed PLY: the face element has no vertex_indices list");
    if (e.properties.empty()) continue;  // records of no bytes: nothing to read
    // Never reserve more than the bytes left can hold (a value is at least one byte, two
    // in text).
    if (is_vertex)
      out.mesh.vertices.reserve(size_t(std::min<uint64_t>(e.count, body.left() / (e.properties.size() * (ascii ? 2 : 1)))));
    std::vector<int64_t> face;
    for (uint64_t r = 0; r < e.count; ++r) {
      Vec3 v{0, 0, 0};
      face.clear();
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        double value = 0;
        auto truncated = [&] {
          return invalid(name, "truncated PLY: the data ends in element '" + e.name.substr(0, 40) + "' record " +
                                   std::to_string(r + 1) + " of " + std::to_string(e.count));
        };
        if (!p.list) {
          if (!body.next(p.item, value)) return truncated();
          if (is_vertex && int(i) == xyz[0]) v.x = value;
          if (is_vertex && int(i) == xyz[1]) v.y = value;
          if (is_vertex && int(i) == xyz[2]) v.z = value;
          continue;
        }
        if (!body.next(p.count, value)) return truncated();
        if (!(value >= 0 && value <= double(kMaxListLength) && value == std::floor(value)))
          return invalid(name, "malformed PLY: element '" + e.name.substr(0, 40) + "' record " + std::to_string(r + 1) +
                                   " has a list of length '" + std::to_string(value) + "'");
        const uint64_t length = uint64_t(value);
        for (uint64_t k = 0; k < length; ++k) {
          if (!body.next(p.item, value)) return truncated();
          if (int(i) != corners) continue;
          if (!(std::fabs(value) < 9e15 && value == std::floor(value)))
            return invalid(name, "malformed PLY: face " + std::to_string(r + 1) + " has vertex index '" +
                                     std::to_string(value) + "'");
          face.push_back(int64_t(value));
        }
      }
      if (is_vertex) out.mesh.vertices.push_back(v);
      if (is_face) {
        if (face.size() < 3) {
          ++out.mesh.short_polygons;
          continue;
        }
        for (size_t k = 1; k + 1 < face.size(); ++k) out.mesh.triangles.push_back({face[0], face[k], face[k + 1]});
      }
    }
  }
  if (out.mesh.vertices.empty() || out.mesh.triangles.empty())
    return invalid(name, "no triangles: the PLY file holds " + std::to_string(out.mesh.vertices.size()) +
                             " vertices and " + std::to_string(out.mesh.triangles.size()) + " faces");
  return out;
}

}  // namespace interlock::io
