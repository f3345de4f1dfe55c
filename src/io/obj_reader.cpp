// obj_reader.cpp — Wavefront OBJ by our own reader, in place of OpenMesh's.
//
// OpenMesh reads an OBJ twice through std::stringstream, one line and one token at a time
// (0.11 s of the Stanford bunny's 0.23 s load, 2 MB); this is one pass over the bytes with
// std::from_chars. What is read is what OpenMesh's reader gives us: "v x y z" (anything
// after the third number ignored), each coordinate parsed as a double and stored as a
// float; "f" corners "i", "i/t", "i//n", "i/t/n", negative i counted back from the
// vertices read so far, repeated corners of a face removed and a face left with fewer
// than three skipped; polygons fan-triangulated; every other record (vt, vn, g, o, s,
// usemtl, mtllib, l, ...) ignored. Indices are passed on unchecked (load_mesh checks them).
// Where OpenMesh went wrong silently, the defect is named instead: a face corner with no
// vertex index (OpenMesh asserted), coordinates that are nan or inf, and a "v" record
// without three numbers (OpenMesh skipped it, shifting every later index).
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// One number at p (the strtod grammar: nan and inf too); false when there is none.
bool parse_double(const char*& p, const char* end, double& v) {
  while (p < end && blank(*p)) ++p;
  const char* start = p + (p < end && *p == '+');  // from_chars takes no leading '+'
  auto [stop, ec] = std::from_chars(start, end, v);
  if (stop == start) return false;
  if (ec == std::errc::result_out_of_range) v = std::strtod(std::string(start, stop).c_str(), nullptr);  // ±inf, or 0
  p = stop;
  return true;
}

/// Drops every repeat of a corner after its first (OpenMesh's remove_duplicated_vertices),
/// in n log n for long polygons; -1 (no such vertex) is kept each time.
void remove_repeated(std::vector<int32_t>& corners) {
  std::vector<uint8_t> drop(corners.size(), 0);
  if (corners.size() <= 16) {
    for (size_t i = 0; i < corners.size(); ++i)
      for (size_t j = 0; j < i && !drop[i]; ++j) drop[i] = corners[i] >= 0 && corners[j] == corners[i];
  } else {
    std::vector<std::pair<int32_t, size_t>> keyed;
    for (size_t i = 0; i < corners.size(); ++i) keyed.push_back({corners[i], i});
    std::sort(keyed.begin(), keyed.end());
    for (size_t k = 1; k < keyed.size(); ++k) drop[keyed[k].second] = keyed[k].first >= 0 && keyed[k].first == keyed[k - 1].first;
  }
  size_t kept = 0;
  for (size_t i = 0; i < corners.size(); ++i)
    if (!drop[i]) corners[kept++] = corners[i];
  corners.resize(kept);
}

}  // namespace

Result<ReadMesh> read_obj(const std::string& path, const std::string& display_name) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto invalid = [&](const std::string& what) { return make_error(ErrorCode::InvalidInput, display_name + ": " + what); };

  ReadMesh out;
  out.format = MeshFormat::Obj;
  RawMesh& mesh = out.mesh;
  std::string bad_corner;  // the first face corner without a vertex index, with its line
  size_t bad_vertex_line = 0;
  int64_t nonfinite = 0;
  std::vector<int32_t> corners;
  const char* p = text.data();
  const char* const end = p + text.size();
  for (size_t line = 1; p < end; ++line) {
    const char* eol = p;
    while (eol < end && *eol != '\n') ++eol;
    while (p < eol && blank(*p)) ++p;
    const char* key = p;
    while (p < eol && !blank(*p)) ++p;
    const size_t key_size = size_t(p - key);
    if (key_size == 1 && *key == 'v') {
      double c[3];
      bool ok = true;
      for (double& x : c) ok = ok && parse_double(p, eol, x);
      if (!ok) {
        if (bad_vertex_line == 0) bad_vertex_line = line;
      } else {
        nonfinite += !(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]));
        mesh.vertices.push_back({double(float(c[0])), double(float(c[1])), double(float(c[2]))});
      }
    } else if (key_size == 1 && *key == 'f') {
      corners.clear();
      while (true) {
        while (p < eol && blank(*p)) ++p;
        if (p >= eol || *p == '#') break;
        const char* token = p;
        while (p < eol && !blank(*p)) ++p;
        const char* digits = token + (*token == '+' || *token == '-');
        if (digits >= p || *digits < '0' || *digits > '9') {
          if (bad_corner.empty())
            bad_corner = "line " + std::to_string(line) + ": face corner '" + std::string(token, std::min<size_t>(32, size_t(p - token))) +
                         "' has no vertex index";
          continue;
        }
        // 1-based, negative counted back from the vertices read so far; -1 for no such
        // vertex (load_mesh names it; such corners are never merged as repeated).
        uint64_t magnitude = 0;
        const auto [stop, ec] = std::from_chars(digits, p, magnitude);
        (void)stop;
        const int64_t n = int64_t(mesh.vertices.size());
        int64_t index = -1;
        if (ec == std::errc() && magnitude >= 1 && magnitude <= uint64_t(INT32_MAX))
          index = *token == '-' ? n - int64_t(magnitude) : int64_t(magnitude) - 1;
        corners.push_back(int32_t(index));
      }
      remove_repeated(corners);
      if (corners.size() >= 3)
        for (size_t i = 1; i + 1 < corners.size(); ++i) mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
    }
    p = eol + (eol < end);
  }
  if (!bad_corner.empty()) return invalid("malformed OBJ: " + bad_corner);
  if (nonfinite > 0)
    return invalid("non-finite coordinates: " + std::to_string(nonfinite) + (nonfinite == 1 ? " vertex" : " vertices"));
  if (bad_vertex_line > 0)
    return invalid("malformed OBJ: line " + std::to_string(bad_vertex_line) + ": a vertex needs three coordinates");
  if (mesh.vertices.empty() || mesh.triangles.empty())
    return invalid("no triangles: the OBJ file holds " + std::to_string(mesh.vertices.size()) + " vertices and " +
                   std::to_string(mesh.triangles.size()) + " faces");
  return out;
}

}  // namespace interlock::io
