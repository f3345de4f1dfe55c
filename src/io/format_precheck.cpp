// format_precheck.cpp — declared counts against the file size, before any parser runs.
//
// A lying header (a binary STL that claims 4 billion triangles, an OFF that declares 1e9
// vertices in 30 bytes) must become one clear error, never a huge allocation or a long
// loop inside a library reader. The bounds here are lower bounds on the bytes each record
// needs, so a valid file always passes.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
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

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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
  const bool has_keyword = tok.size() >= 3 && tok.compare(tok.size() - 3, 3, "OFF") == 0;
  if (has_keyword) {
    if (!tokens.next(tok)) return invalid(name, "truncated OFF: header has no counts");
    if (tok == "BINARY") return Ok{};  // binary counts are not text; OpenMesh checks them
  }
  long long nv = 0, nf = 0, ne = 0;
  std::string tf, te;
  if (!parse_count(tok, nv) || !tokens.next(tf) || !parse_count(tf, nf) || !tokens.next(te) ||
      !parse_count(te, ne))
    return invalid(name, "not an OFF file: header is not 'OFF' followed by vertex, face and edge counts");
  // Each vertex needs at least three numbers and separators, each face at least four.
  const std::uintmax_t needed = 6ull * static_cast<std::uintmax_t>(nv) +
                                8ull * static_cast<std::uintmax_t>(nf);
  if (needed > size + 1)
    return invalid(name, "truncated OFF: header declares " + std::to_string(nv) + " vertices and " +
                             std::to_string(nf) + " faces (at least " + std::to_string(needed) +
                             " bytes), the file has " + std::to_string(size) + " bytes");
  return Ok{};
}

/// Plain text OFF, line by line (comments dropped): every vertex line holds exactly three
/// numbers, every face line a count in [3, 65536] and at least that many indices, each in
/// range. OpenMesh's reader trusts these: a vertex line with a fourth number shifted its
/// parse and it reserved a 2 GiB face (found by fuzz_read_off). Other OFF flavours (COFF,
/// NOFF, binary) are left to the reader.
Status precheck_off_records(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> tokens;
  auto next_record = [&](long long& line_no) {
    while (std::getline(in, line)) {
      ++line_no;
      const size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      std::istringstream words(line);
      tokens.clear();
      for (std::string t; words >> t;) tokens.push_back(t);
      if (!tokens.empty()) return true;
    }
    return false;
  };
  long long line_no = 0;
  if (!next_record(line_no)) return Ok{};
  size_t first = 0;
  if (tokens[0] != "OFF") return Ok{};  // another flavour, or counts without a keyword
  if (tokens.size() == 1) {
    if (!next_record(line_no)) return Ok{};
  } else {
    first = 1;
  }
  long long nv = 0, nf = 0;
  if (tokens.size() < first + 2 || !parse_count(tokens[first], nv) || !parse_count(tokens[first + 1], nf)) return Ok{};
  for (long long v = 0; v < nv; ++v) {
    if (!next_record(line_no)) return Ok{};  // short files: precheck_off and the reader say so
    if (tokens.size() != 3)
      return invalid(name, "malformed OFF: line " + std::to_string(line_no) + " holds " + std::to_string(tokens.size()) +
                               " numbers for a vertex (OFF vertices have 3)");
  }
  for (long long f = 0; f < nf; ++f) {
    if (!next_record(line_no)) return Ok{};
    long long k = 0;
    if (!parse_count(tokens[0], k) || k < 3 || k > 65536 || tokens.size() < size_t(k) + 1)
      return invalid(name, "malformed OFF: line " + std::to_string(line_no) + " is no face ('" + line.substr(0, 40) + "')");
    for (long long i = 1; i <= k; ++i) {
      long long index = 0;
      if (!parse_count(tokens[size_t(i)], index) || index >= nv)
        return invalid(name, "malformed OFF: line " + std::to_string(line_no) + " has vertex index '" + tokens[size_t(i)] +
                                 "' (the file has " + std::to_string(nv) + " vertices)");
    }
  }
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
  // It must be a line of its own: OpenMesh's reader never returned on "end_headerddd..."
  // (found by fuzz_read_ply as a timeout).
  const size_t after = end + 10;
  if ((end > 0 && head[end - 1] != '\n') ||
      !(after < head.size() && (head[after] == '\n' || (head[after] == '\r' && after + 1 < head.size() && head[after + 1] == '\n'))))
    return invalid(name, "malformed PLY: 'end_header' is not a line of its own");
  std::istringstream lines(head.substr(0, end));
  std::string line;
  bool ascii = true;
  std::uintmax_t needed = 0, element_bytes = 0;
  long long element_count = 0;
  std::string element_name;
  std::vector<std::pair<std::string, long long>> elements;
  std::vector<int> xyz_columns;  // property positions of x, y, z in the vertex element
  int column = 0;
  auto close_element = [&] {
    needed += element_bytes * static_cast<std::uintmax_t>(element_count);
    element_bytes = 0;
    element_count = 0;
  };
  for (size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(head[i]);
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t')
      return invalid(name, "malformed PLY: binary bytes in the header (byte " + std::to_string(i) + ")");
  }
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w == "property" && elements.empty()) return invalid(name, "malformed PLY: a property before any element");
    if (!w.empty() && w != "ply" && w != "format" && w != "comment" && w != "obj_info" && w != "element" &&
        w != "property")
      return invalid(name, "malformed PLY: unknown header line '" + line.substr(0, 40) + "'");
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
      column = 0;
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
        ++column;
      } else {
        const int ts = ply_type_size(type);
        if (ts == 0) return invalid(name, "malformed PLY: unknown property type '" + type + "'");
        element_bytes += ascii ? 2 : static_cast<std::uintmax_t>(ts);
        std::string prop;
        words >> prop;
        if (element_name == "vertex" && (prop == "x" || prop == "y" || prop == "z"))
          xyz_columns.push_back(column);
        ++column;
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
  if (ascii && !xyz_columns.empty()) {
    // One record per line; skip the elements before "vertex", then check x, y, z.
    const std::string text = read_all(path);
    size_t pos = text.find('\n', text.find("end_header"));
    pos = pos == std::string::npos ? text.size() : pos + 1;
    auto next_line = [&](size_t at) {
      const size_t nl = text.find('\n', at);
      return nl == std::string::npos ? text.size() : nl + 1;
    };
    int64_t bad = 0;
    for (const auto& [ename, n] : elements) {
      for (long long k = 0; k < n && pos < text.size(); ++k) {
        const size_t line_end = next_line(pos);
        if (ename == "vertex") {
          const char* p = text.data() + pos;
          const char* line_stop = text.data() + line_end;
          bool nonfinite = false;
          for (int col = 0; p < line_stop; ++col) {
            char* stop = nullptr;
            const double v = std::strtod(p, &stop);
            if (stop == p) break;
            if (!std::isfinite(v) &&
                std::find(xyz_columns.begin(), xyz_columns.end(), col) != xyz_columns.end())
              nonfinite = true;
            p = stop;
          }
          bad += nonfinite ? 1 : 0;
        }
        pos = line_end;
      }
      if (ename == "vertex") break;
    }
    if (bad > 0)
      return invalid(name, std::string("non-finite coordinates: ") + std::to_string(bad) +
                               (bad == 1 ? " vertex" : " vertices"));
  }
  return Ok{};
}

/// Parses up to `count` numbers at `p` with strtod (which, unlike the iostream parsing the
/// library readers use, understands nan and inf) and reports whether any is not finite.
bool has_nonfinite(const char*& p, const char* end, int count) {
  bool bad = false;
  for (int i = 0; i < count && p < end; ++i) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    char* stop = nullptr;
    const double v = std::strtod(p, &stop);
    if (stop == p) break;
    if (!std::isfinite(v)) bad = true;
    p = stop;
  }
  return bad;
}

/// Text formats: vertices whose coordinates are nan or inf. OpenMesh's text readers fail on
/// such tokens mid-record and silently misread the rest of the file, so the defect must be
/// found here, by name, before they run.
int64_t count_nonfinite_text_vertices(const std::string& text, MeshFormat format) {
  int64_t count = 0;
  const char* p = text.data();
  const char* end = p + text.size();
  auto next_line = [&] {
    while (p < end && *p != '\n') ++p;
    if (p < end) ++p;
  };
  auto skip_blank = [&] {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  };
  if (format == MeshFormat::Stl) {
    const std::string key = "vertex";
    while (p < end) {
      skip_blank();
      if (static_cast<size_t>(end - p) > key.size() && std::equal(key.begin(), key.end(), p) &&
          (p[key.size()] == ' ' || p[key.size()] == '\t')) {
        p += key.size();
        if (has_nonfinite(p, end, 3)) ++count;
      }
      next_line();
    }
  } else if (format == MeshFormat::Off) {
    // Header keyword and counts, then nv vertex records; comments and blank lines skipped.
    long long nv = -1;
    int header_numbers = 0;
    while (p < end && nv < 0) {
      skip_blank();
      if (p < end && (*p == '#' || *p == '\n')) {
        next_line();
        continue;
      }
      if (p < end && std::isalpha(static_cast<unsigned char>(*p))) {
        while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
        continue;
      }
      char* stop = nullptr;
      const long long v = std::strtoll(p, &stop, 10);
      if (stop == p) return 0;
      p = stop;
      if (header_numbers++ == 0) nv = v;
    }
    next_line();
    for (long long i = 0; i < nv && p < end;) {
      skip_blank();
      if (p < end && (*p == '#' || *p == '\n')) {
        next_line();
        continue;
      }
      if (has_nonfinite(p, end, 3)) ++count;
      next_line();
      ++i;
    }
  }
  return count;
}

}  // namespace

bool is_binary_stl(const std::string& path, std::uintmax_t size) {
  const std::string head = read_prefix(path, 84);
  uint32_t n = 0;
  if (head.size() == 84) std::memcpy(&n, head.data() + 80, 4);
  return head.size() == 84 && size == 84 + 50 * static_cast<std::uintmax_t>(n);
}

Status precheck_file(const std::string& path, const std::string& display_name, MeshFormat format,
                     std::uintmax_t size) {
  switch (format) {
    case MeshFormat::Stl: {
      Status st = precheck_stl(path, display_name, size);
      if (!st) return st;
      if (is_binary_stl(path, size)) return Ok{};  // binary: floats are checked later
      break;
    }
    case MeshFormat::Off: {
      Status st = precheck_off(path, display_name, size);
      if (st) st = precheck_off_records(read_all(path), display_name);
      if (!st) return st;
      break;
    }
    case MeshFormat::Ply: return precheck_ply(path, display_name, size);
    case MeshFormat::Obj:  // read_obj checks as it reads
    case MeshFormat::Gltf:
    case MeshFormat::Glb: return Ok{};
  }
  // Text STL, OFF: coordinates that are not finite.
  const int64_t bad = count_nonfinite_text_vertices(read_all(path), format);
  if (bad > 0)
    return invalid(display_name, std::string("non-finite coordinates: ") + std::to_string(bad) +
                                     (bad == 1 ? " vertex" : " vertices"));
  return Ok{};
}

}  // namespace interlock::io
