// openmesh_reader.cpp — ASCII STL and OFF through OpenMesh's readers, into a raw soup.
//
// OpenMesh's own mesh kernels cannot hold what validation must see (non-manifold edges,
// flipped faces: add_face reports "complex edge" and silently duplicates vertices, see
// TOOLCHAIN.md 5.4), so we hand the readers an importer that records a plain soup.
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "io/read_mesh_file.h"

namespace interlock::io {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using OpenMesh::VertexHandle;
using StatusInfo = OpenMesh::Attributes::StatusInfo;

/// Records vertices and faces; ignores every attribute. Never dereferences a handle.
class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  explicit SoupImporter(RawMesh& out) : out_(out) {}

  VertexHandle add_vertex(const Vec3f& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex(const Vec3d& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex() override { return push({0, 0, 0}); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(const VHandles& ids) override {
    if (ids.size() < 3) {
      ++out_.short_polygons;
      return FaceHandle();
    }
    for (size_t i = 1; i + 1 < ids.size(); ++i) {
      out_.triangles.push_back({ids[0].idx(), ids[i].idx(), ids[i + 1].idx()});
    }
    ++faces_;
    return FaceHandle(static_cast<int>(faces_ - 1));
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_point(VertexHandle vh, const Vec3f& p) override {
    if (vh.idx() >= 0 && static_cast<size_t>(vh.idx()) < out_.vertices.size())
      out_.vertices[static_cast<size_t>(vh.idx())] = {p[0], p[1], p[2]};
  }
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
  bool is_triangle_mesh() const override { return false; }
  size_t n_vertices() const override { return out_.vertices.size(); }
  size_t n_faces() const override { return faces_; }
  size_t n_edges() const override { return 0; }

 private:
  VertexHandle push(Vec3 p) {
    out_.vertices.push_back(p);
    return VertexHandle(static_cast<int>(out_.vertices.size() - 1));
  }
  RawMesh& out_;
  size_t faces_ = 0;
};

/// OpenMesh prints its complaints on std::cerr/omerr; capture them for our own message.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostringstream buffer_;
  std::streambuf* old_;
};

/// OFF allows '#' comments anywhere (CGAL writes them before the header and between the
/// vertex and face blocks); OpenMesh's OFF reader stops at them. Returns the text with
/// every comment cut to its line end, or an empty string when the file has none or is
/// binary OFF.
std::string off_without_comments(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find('#') == std::string::npos || text.find("BINARY") < 64) return std::string();
  std::string out;
  out.reserve(text.size());
  bool in_comment = false;
  for (char c : text) {
    if (c == '#') in_comment = true;
    if (c == '\n') in_comment = false;
    if (!in_comment && !(out.empty() && std::isspace(static_cast<unsigned char>(c)))) out.push_back(c);
  }
  return out;
}

/// A private temporary file, removed when it goes out of scope.
class TempFile {
 public:
  TempFile(const std::string& contents, const std::string& extension) {
    std::error_code ec;
    auto dir = std::filesystem::temp_directory_path(ec);
    if (ec) return;
    std::string pattern = (dir / "interlock-XXXXXX").string();
    int fd = mkstemp(pattern.data());
    if (fd < 0) return;
    close(fd);
    std::filesystem::remove(pattern, ec);
    path_ = pattern + extension;
    std::ofstream out(path_, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    if (!out) path_.clear();
  }
  ~TempFile() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string first_line(const std::string& text) {
  auto end = text.find('\n');
  return text.substr(0, end);
}

}  // namespace

Result<ReadMesh> read_with_openmesh(const std::string& path, const std::string& display_name,
                                    MeshFormat format) {
  ReadMesh out;
  out.format = format;
  out.weld_by_position = format == MeshFormat::Stl;
  SoupImporter importer(out.mesh);
  OpenMesh::IO::Options options;  // Default: positions and faces only
  bool ok = false;
  std::string complaints;
  {
    CerrCapture capture;
    try {
      const std::string stripped =
          format == MeshFormat::Off ? off_without_comments(path) : std::string();
      if (!stripped.empty()) {
        // OpenMesh reads text OFF only from files (its stream path assumes binary).
        TempFile temp(stripped, ".off");
        ok = !temp.path().empty() && OpenMesh::IO::IOManager().read(temp.path(), importer, options);
      } else {
        ok = OpenMesh::IO::IOManager().read(path, importer, options);
      }
    } catch (const std::exception& e) {
      return make_error(ErrorCode::InvalidInput,
                        display_name + ": unreadable " + format_name(format) + ": " + e.what());
    }
    complaints = capture.text();
  }
  if (!ok) {
    std::string why = first_line(complaints);
    return make_error(ErrorCode::InvalidInput,
                      display_name + ": unreadable " + format_name(format) + " file" +
                          (why.empty() ? "" : " (" + why + ")"));
  }
  if (out.mesh.vertices.empty() || out.mesh.triangles.empty()) {
    return make_error(ErrorCode::InvalidInput,
                      display_name + ": no triangles: the " + format_name(format) +
                          " file holds " + std::to_string(out.mesh.vertices.size()) +
                          " vertices and " + std::to_string(out.mesh.triangles.size()) +
                          " faces");
  }
  if (!complaints.empty()) out.warnings.push_back("reader: " + first_line(complaints));
  return out;
}

}  // namespace interlock::io
