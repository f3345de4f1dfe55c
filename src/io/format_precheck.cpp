// format_precheck.cpp — declared counts against the file size, before any parser runs.
//
// A lying header (a binary STL that claims 4 billion triangles, an OFF that declares 1e9
// vertices in 30 bytes) must become one clear error, never a huge allocation or a long
// loop inside a library reader. The bounds here are lower bounds on the bytes each record
// needs, so a valid file always passes.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

std::string read_prefix(const std::string& path, size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<size_t>(in.gcount()));
  return s;
}

Error invalid(const std::string& name, const std::string& what) {
  return make_error(ErrorCode::InvalidInput, name + ": " + what);
}

Status precheck_stl(const std::string& path, const std::string& name, std::uintmax_t size) {
  const std::string head = read_prefix(path, 84);
  size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  const bool says_solid = head.compare(i, 5, "solid") == 0;
  if (size >= 84) {
    uint32_t n;
    std::memcpy(&n, head.data() + 80, 4);
    const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(n);
    if (expected == size) return Ok{};  // a well-formed binary STL, whatever its header says
    // Text STL starts with "solid" and contains no NUL bytes in its first record.
    if (says_solid && head.find('\0') == std::string::npos) return Ok{};
    return invalid(name, "truncated or malformed binary STL: header declares " +
                             std::to_string(n) + " triangles (" + std::to_string(expected) +
                             " bytes), the file has " + std::to_string(size) + " bytes");
  }
  if (says_solid) return Ok{};
  return invalid(name, "not an STL file: " + std::to_string(size) +
                           " bytes, too short for binary STL and no 'solid' header");
}

/// Reads whitespace-separated tokens, skipping '#' comments, from a text prefix.
class Tokens {
 public:
  explicit Tokens(const std::string& text) : text_(text) {}
  bool next(std::string& tok) {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= text_.size()) return false;
    size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    tok = text_.substr(start, pos_ - start);
    return true;
  }

 private:
  const std::string& text_;
  size_t pos_ = 0;
};

bool parse_count(const std::string& tok, long long& value) {
  if (tok.empty() || tok.size() > 18) return false;
  for (char c : tok)
    if (c < '0' || c > '9') return false;
  value = std::stoll(tok);
  return true;
}

Status precheck_off(const std::string& path, const std::string& name, std::uintmax_t size) {
  const std::string head = read_prefix(path, 4096);
  Tokens tokens(head);
  std::string tok;
  if (!tokens.next(tok)) return invalid(name, "not an OFF file: no header");
  bool binary = false;
  const bool has_keyword = tok.size() >= 3 && tok.compare(tok.size() - 3, 3, "OFF") == 0;
  if (has_keyword) {
    if (!tokens.next(tok)) return invalid(name, "truncated OFF: header has no counts");
    if (tok == "BINARY") {
      binary = true;
      return Ok{};  // binary OFF counts are not text; OpenMesh checks them itself
    }
  }
  long long nv = 0, nf = 0, ne = 0;
  std::string tf, te;
  if (!parse_count(tok, nv) || !tokens.next(tf) || !parse_count(tf, nf) || !tokens.next(te) ||
      !parse_count(te, ne))
    return invalid(name, "not an OFF file: header is not 'OFF' followed by vertex, face and edge counts");
  (void)binary;
  // Each vertex needs at least three numbers and separators, each face at least four.
  const std::uintmax_t needed = 6ull * static_cast<std::uintmax_t>(nv) +
                                8ull * static_cast<std::uintmax_t>(nf);
  if (needed > size + 1)
    return invalid(name, "truncated OFF: header declares " + std::to_string(nv) + " vertices and " +
                             std::to_string(nf) + " faces (at least " + std::to_string(needed) +
                             " bytes), the file has " + std::to_string(size) + " bytes");
  return Ok{};
}

int ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
      t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

Status precheck_ply(const std::string& path, const std::string& name, std::uintmax_t size) {
  const std::string head = read_prefix(path, 65536);
  const size_t end = head.find("end_header");
  if (head.compare(0, 3, "ply") != 0) return invalid(name, "not a PLY file: no 'ply' magic");
  if (end == std::string::npos)
    return invalid(name, "malformed PLY: no 'end_header' in the first 64 KiB");
  std::istringstream lines(head.substr(0, end));
  std::string line;
  bool ascii = true;
  std::uintmax_t needed = 0, element_bytes = 0;
  long long element_count = 0;
  std::string element_name;
  std::vector<std::pair<std::string, long long>> elements;
  auto close_element = [&] {
    needed += element_bytes * static_cast<std::uintmax_t>(element_count);
    element_bytes = 0;
    element_count = 0;
  };
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w == "format") {
      std::string f;
      words >> f;
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
        return invalid(name, "malformed PLY: unknown format '" + f + "'");
      ascii = f == "ascii";
    } else if (w == "element") {
      close_element();
      std::string count;
      words >> element_name >> count;
      if (!parse_count(count, element_count))
        return invalid(name, "malformed PLY: element '" + element_name + "' has count '" + count + "'");
      elements.emplace_back(element_name, element_count);
    } else if (w == "property") {
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        const int cs = ply_type_size(count_type), is = ply_type_size(item_type);
        if (cs == 0 || is == 0) return invalid(name, "malformed PLY: bad list property types");
        // A face list holds at least its count; faces need 3 items to be faces at all.
        element_bytes += ascii ? 2 : static_cast<std::uintmax_t>(cs);
      } else {
        const int ts = ply_type_size(type);
        if (ts == 0) return invalid(name, "malformed PLY: unknown property type '" + type + "'");
        element_bytes += ascii ? 2 : static_cast<std::uintmax_t>(ts);
      }
    }
  }
  close_element();
  if (needed > size + 1) {
    std::string counts;
    for (const auto& [ename, n] : elements)
      counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + ename;
    return invalid(name, "truncated PLY: header declares " + counts + " (at least " +
                             std::to_string(needed) + " bytes), the file has " +
                             std::to_string(size) + " bytes");
  }
  return Ok{};
}

}  // namespace

Status precheck_file(const std::string& path, const std::string& display_name, MeshFormat format,
                     std::uintmax_t size) {
  switch (format) {
    case MeshFormat::Stl: return precheck_stl(path, display_name, size);
    case MeshFormat::Off: return precheck_off(path, display_name, size);
    case MeshFormat::Ply: return precheck_ply(path, display_name, size);
    case MeshFormat::Obj:
    case MeshFormat::Gltf:
    case MeshFormat::Glb: return Ok{};
  }
  return Ok{};
}

}  // namespace interlock::io
